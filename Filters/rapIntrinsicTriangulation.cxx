#include "rapIntrinsicTriangulation.h"

#include <algorithm>
#include <cmath>

namespace rap
{

namespace
{
// Four times the area of a triangle with side lengths x, y, z: Kahan's
// rearrangement of Heron's formula, accurate for needle-like triangles.
double FourTimesArea(double x, double y, double z)
{
  if (x < y)
  {
    std::swap(x, y);
  }
  if (x < z)
  {
    std::swap(x, z);
  }
  if (y < z)
  {
    std::swap(y, z);
  }
  const double p = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
  return p > 0.0 ? std::sqrt(p) : 0.0;
}

// Interior angle opposite side a in a triangle with sides a, b, c:
// tan = 4 area / (b^2 + c^2 - a^2), stable for angles near 0 and pi.
double OppositeAngle(double a, double b, double c)
{
  return std::atan2(FourTimesArea(a, b, c), b * b + c * c - a * a);
}

// A direction angle at v: modulo the angle sum inside; a boundary fan never
// wraps (the angle stays in [0, Theta] up to round-off, which must not wrap).
double WrapAt(const SurfaceMesh& mesh, int v, double angle)
{
  if (mesh.IsBoundaryVertex(v))
  {
    return angle;
  }
  const double period = mesh.AngleSum(v);
  angle = std::fmod(angle, period);
  return angle < 0.0 ? angle + period : angle;
}
}

IntrinsicTriangulation::IntrinsicTriangulation(const SurfaceMesh& mesh)
  : Mesh(mesh)
{
  // Most meshes are Delaunay already: test the mesh's own weights first and
  // store nothing when no edge needs a flip.
  std::vector<int> pending;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.Twin(mesh.EdgeHalfEdgeOf(e)) >= 0 && mesh.CotanWeight(e) < -0.5 * Tolerance)
    {
      pending.push_back(e);
    }
  }
  if (pending.empty())
  {
    return;
  }
  this->Initialise();
  const int ne = mesh.NumberOfEdges();
  std::vector<char> queued(ne, 0);
  for (int e : pending)
  {
    queued[e] = 1;
  }
  // Flipping terminates in exact arithmetic; the cap only guards against
  // round-off cycling between two nearly cocircular configurations.
  const long long cap = 100LL * ne + 1000;
  while (!pending.empty() && this->Flips < cap)
  {
    const int e = pending.back();
    pending.pop_back();
    queued[e] = 0;
    if (this->IsDelaunay(e) || !this->Flip(e))
    {
      continue;
    }
    ++this->Flips;
    // The four edges around the new one may have stopped being Delaunay.
    const int h = this->EdgeHalfEdges[e];
    for (int g : { h, this->Twins[h] })
    {
      for (int k = 1; k < 3; ++k)
      {
        const int q = 3 * (g / 3) + (g % 3 + k) % 3;
        const int edge = this->Edges[q];
        if (this->Twins[q] >= 0 && !queued[edge])
        {
          queued[edge] = 1;
          pending.push_back(edge);
        }
      }
    }
  }
}

void IntrinsicTriangulation::Initialise()
{
  const SurfaceMesh& mesh = this->Mesh;
  const int nf = mesh.NumberOfFaces();
  const int nh = 3 * nf;
  this->Faces = mesh.GetTriangles();
  this->Twins.resize(nh);
  this->Edges.resize(nh);
  this->Angles.resize(nh);
  this->Signposts.assign(nh, 0.0);
  this->Changed.assign(nf, 0);
  for (int h = 0; h < nh; ++h)
  {
    this->Twins[h] = mesh.Twin(h);
    this->Edges[h] = mesh.EdgeOf(h);
    this->Angles[h] = mesh.CornerAngle(h / 3, h % 3);
  }
  this->EdgeHalfEdges.resize(mesh.NumberOfEdges());
  this->Lengths.resize(mesh.NumberOfEdges());
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    this->EdgeHalfEdges[e] = h;
    this->Lengths[e] = (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm();
  }
  // Signposts: running sums of the corner angles around each fan, so that
  // spoke k gets SpokeAngle(v, k) / AngleScale(v). The face between spokes k
  // and k + 1 is (v, spoke k, spoke k + 1): its half-edge leaving v is spoke k.
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    double theta = 0.0;
    for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
    {
      const int f = mesh.SpokeFace(v, k);
      const Triangle& t = mesh.Face(f);
      const int corner = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      this->Signposts[3 * f + corner] = theta;
      theta += mesh.CornerAngle(f, corner);
    }
  }
}

double IntrinsicTriangulation::OppositeCotan(int h) const
{
  const double angle = this->Angles[3 * (h / 3) + (h % 3 + 2) % 3];
  return std::cos(angle) / std::sin(angle);
}

bool IntrinsicTriangulation::IsDelaunay(int e) const
{
  const int h = this->EdgeHalfEdges[e];
  const int t = this->Twins[h];
  return t < 0 || this->OppositeCotan(h) + this->OppositeCotan(t) >= -Tolerance;
}

int IntrinsicTriangulation::NumberOfNonDelaunayEdges() const
{
  int count = 0;
  if (this->Flips == 0)
  {
    for (int e = 0; e < this->Mesh.NumberOfEdges(); ++e)
    {
      const bool interior = this->Mesh.Twin(this->Mesh.EdgeHalfEdgeOf(e)) >= 0;
      count += interior && this->Mesh.CotanWeight(e) < -0.5 * Tolerance ? 1 : 0;
    }
    return count;
  }
  for (int e = 0; e < static_cast<int>(this->EdgeHalfEdges.size()); ++e)
  {
    count += this->IsDelaunay(e) ? 0 : 1;
  }
  return count;
}

void IntrinsicTriangulation::SetCornerAngles(int f)
{
  const double l0 = this->Lengths[this->Edges[3 * f]];
  const double l1 = this->Lengths[this->Edges[3 * f + 1]];
  const double l2 = this->Lengths[this->Edges[3 * f + 2]];
  // Corner k lies between half-edges k and k + 2; the side opposite it is k + 1.
  this->Angles[3 * f] = OppositeAngle(l1, l0, l2);
  this->Angles[3 * f + 1] = OppositeAngle(l2, l1, l0);
  this->Angles[3 * f + 2] = OppositeAngle(l0, l2, l1);
  this->Changed[f] = 1;
}

bool IntrinsicTriangulation::Flip(int e)
{
  // Edge a-b between triangles f1 = (a, b, c) and f2 = (b, a, d) becomes c-d
  // between f1 = (d, c, a) and f2 = (c, d, b); the four outer half-edges move
  // with their twins, edges and signposts.
  const int h = this->EdgeHalfEdges[e];
  const int t = this->Twins[h];
  const int f1 = h / 3, f2 = t / 3;
  const int nh = 3 * f1 + (h % 3 + 1) % 3, ph = 3 * f1 + (h % 3 + 2) % 3; // b->c, c->a
  const int nt = 3 * f2 + (t % 3 + 1) % 3, pt = 3 * f2 + (t % 3 + 2) % 3; // a->d, d->b
  const int a = this->From(h), b = this->To(h), c = this->From(ph), d = this->From(pt);
  if (f1 == f2 || c == d)
  {
    return false; // a self-folded pair: the new edge would be a loop
  }
  // The new length: lay the quad flat with a at the origin and b on the x axis.
  const double l = this->Lengths[e];
  const double lac = this->Lengths[this->Edges[ph]], lbc = this->Lengths[this->Edges[nh]];
  const double lad = this->Lengths[this->Edges[nt]], lbd = this->Lengths[this->Edges[pt]];
  const double xc = (l * l + lac * lac - lbc * lbc) / (2.0 * l);
  const double yc = 0.5 * FourTimesArea(l, lac, lbc) / l;
  const double xd = (l * l + lad * lad - lbd * lbd) / (2.0 * l);
  const double yd = -0.5 * FourTimesArea(l, lad, lbd) / l;
  const double length = std::hypot(xc - xd, yc - yd);

  // Old half-edge -> new slot for the four outer ones.
  const int from[4] = { ph, nt, pt, nh };
  const int to[4] = { 3 * f1 + 1, 3 * f1 + 2, 3 * f2 + 1, 3 * f2 + 2 };
  int twin[4], edge[4];
  double signpost[4];
  for (int k = 0; k < 4; ++k)
  {
    twin[k] = this->Twins[from[k]];
    edge[k] = this->Edges[from[k]];
    signpost[k] = this->Signposts[from[k]];
  }
  this->Faces[f1] = { d, c, a };
  this->Faces[f2] = { c, d, b };
  for (int k = 0; k < 4; ++k)
  {
    int g = twin[k];
    for (int m = 0; m < 4; ++m)
    {
      g = twin[k] == from[m] ? to[m] : g; // a twin that moved too (tiny meshes)
    }
    this->Twins[to[k]] = g;
    if (g >= 0)
    {
      this->Twins[g] = to[k];
    }
    this->Edges[to[k]] = edge[k];
    this->EdgeHalfEdges[edge[k]] = to[k];
    this->Signposts[to[k]] = signpost[k];
  }
  this->Twins[3 * f1] = 3 * f2;
  this->Twins[3 * f2] = 3 * f1;
  this->Edges[3 * f1] = this->Edges[3 * f2] = e;
  this->EdgeHalfEdges[e] = 3 * f1;
  this->Lengths[e] = length;
  this->SetCornerAngles(f1);
  this->SetCornerAngles(f2);
  // d->c follows d->b by the angle at d in (c, d, b); c->d follows c->a by
  // the angle at c in (d, c, a).
  this->Signposts[3 * f1] =
    WrapAt(this->Mesh, d, this->Signposts[3 * f2 + 1] + this->Angles[3 * f2 + 1]);
  this->Signposts[3 * f2] =
    WrapAt(this->Mesh, c, this->Signposts[3 * f1 + 1] + this->Angles[3 * f1 + 1]);
  return true;
}

IntrinsicTriangulation::Edge IntrinsicTriangulation::GetEdge(int e) const
{
  const int h = this->EdgeHalfEdges[e];
  const int t = this->Twins[h];
  Edge edge;
  edge.A = this->From(h);
  edge.B = this->To(h);
  edge.AngleA = this->Signposts[h];
  // A boundary half-edge leaves A as its first spoke and reaches B as B's
  // last one, at B's whole angle sum.
  edge.AngleB = t >= 0 ? this->Signposts[t] : this->Mesh.AngleSum(edge.B);
  if (!this->Changed[h / 3] && (t < 0 || !this->Changed[t / 3]))
  {
    edge.Weight = this->Mesh.CotanWeight(e); // untouched: exactly the mesh's
  }
  else
  {
    edge.Weight = 0.5 * (this->OppositeCotan(h) + (t >= 0 ? this->OppositeCotan(t) : 0.0));
  }
  return edge;
}

} // namespace rap
