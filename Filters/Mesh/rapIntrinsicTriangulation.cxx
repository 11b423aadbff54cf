#include "rapIntrinsicTriangulation.h"

#include "rapMath.h"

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

}

double IntrinsicTriangulation::AngleSum(int v) const
{
  return v < this->Mesh.NumberOfVertices() ? this->Mesh.AngleSum(v) : rap::Pi;
}

bool IntrinsicTriangulation::IsBoundaryVertex(int v) const
{
  return v >= this->Mesh.NumberOfVertices() || this->Mesh.IsBoundaryVertex(v);
}

double IntrinsicTriangulation::WrapAt(int v, double angle) const
{
  // Modulo the angle sum inside; a boundary fan never wraps (its angles stay
  // in [0, Theta] up to round-off, which must not wrap to 0).
  if (this->IsBoundaryVertex(v))
  {
    return angle;
  }
  const double period = this->AngleSum(v);
  angle = std::fmod(angle, period);
  return angle < 0.0 ? angle + period : angle;
}

IntrinsicTriangulation::IntrinsicTriangulation(const SurfaceMesh& mesh)
  : Mesh(mesh)
{
  // Most meshes are Delaunay already, boundary included: test the mesh's own
  // weights first and store nothing when no edge needs a flip or a split.
  std::vector<int> pending;
  int boundary = 0;
  bool encroached = false;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const bool interior = mesh.Twin(mesh.EdgeHalfEdgeOf(e)) >= 0;
    boundary += interior ? 0 : 1;
    if (mesh.CotanWeight(e) < -0.5 * Tolerance)
    {
      encroached = encroached || !interior;
      if (interior)
      {
        pending.push_back(e);
      }
    }
  }
  if (pending.empty() && !encroached)
  {
    return;
  }
  this->Initialise();
  std::vector<char> queued(mesh.NumberOfEdges(), 0);
  for (int e : pending)
  {
    queued[e] = 1;
  }
  this->FlipAll(pending, queued);
  this->RefineBoundary(4 * boundary + 64, pending, queued);
}

void IntrinsicTriangulation::Enqueue(int e, std::vector<int>& pending, std::vector<char>& queued)
{
  if (e >= static_cast<int>(queued.size()))
  {
    queued.resize(e + 1, 0);
  }
  if (this->Twins[this->EdgeHalfEdges[e]] >= 0 && !queued[e])
  {
    queued[e] = 1;
    pending.push_back(e);
  }
}

void IntrinsicTriangulation::FlipAll(std::vector<int>& pending, std::vector<char>& queued)
{
  // Flipping terminates in exact arithmetic; the cap only guards against
  // round-off cycling between two nearly cocircular configurations.
  const long long cap = 100LL * this->NumberOfEdges() + 1000 + this->Flips;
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
        this->Enqueue(this->Edges[3 * (g / 3) + (g % 3 + k) % 3], pending, queued);
      }
    }
  }
}

void IntrinsicTriangulation::RefineBoundary(
  int cap, std::vector<int>& pending, std::vector<char>& queued)
{
  // A boundary edge opposite an obtuse angle (its diametral circle holds the
  // opposite vertex) is split at the foot of the altitude, which leaves two
  // right angles there; flips then restore Delaunay inside. The cap stops
  // cascades near sharp boundary corners (what is left gets clamped).
  while (this->Inserted < cap)
  {
    std::vector<int> encroached;
    for (int e = 0; e < this->NumberOfEdges(); ++e)
    {
      const int h = this->EdgeHalfEdges[e];
      if (this->Twins[h] < 0 && this->OppositeCotan(h) < -Tolerance)
      {
        encroached.push_back(e);
      }
    }
    if (encroached.empty())
    {
      return;
    }
    for (int e : encroached)
    {
      const int h = this->EdgeHalfEdges[e];
      if (this->Inserted < cap && this->OppositeCotan(h) < -Tolerance)
      {
        this->Split(h, pending, queued);
      }
    }
    this->FlipAll(pending, queued);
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

int IntrinsicTriangulation::NumberOfEdges() const
{
  return this->IsMesh() ? this->Mesh.NumberOfEdges() : static_cast<int>(this->EdgeHalfEdges.size());
}

int IntrinsicTriangulation::NumberOfNonDelaunayEdges() const
{
  int count = 0;
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    if (this->IsMesh())
    {
      count += this->Mesh.CotanWeight(e) < -0.5 * Tolerance ? 1 : 0;
    }
    else
    {
      const int h = this->EdgeHalfEdges[e];
      const bool boundary = this->Twins[h] < 0;
      count += (boundary ? this->OppositeCotan(h) < -Tolerance : !this->IsDelaunay(e)) ? 1 : 0;
    }
  }
  return count;
}

Vec3 IntrinsicTriangulation::InsertedPoint(int v) const
{
  // On the mesh's boundary, which is straight between the original vertices.
  const int nv = this->Mesh.NumberOfVertices();
  if (v < nv)
  {
    return this->Mesh.Point(v);
  }
  const Insertion& at = this->Insertions[v - nv];
  return (1.0 - at.T) * this->InsertedPoint(at.A) + at.T * this->InsertedPoint(at.B);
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
  this->Signposts[3 * f1] = this->WrapAt(d, this->Signposts[3 * f2 + 1] + this->Angles[3 * f2 + 1]);
  this->Signposts[3 * f2] = this->WrapAt(c, this->Signposts[3 * f1 + 1] + this->Angles[3 * f1 + 1]);
  return true;
}

void IntrinsicTriangulation::Split(int h, std::vector<int>& pending, std::vector<char>& queued)
{
  // Boundary half-edge a->b of f = (a, b, p) at the foot F of the altitude
  // from p: f becomes (a, F, p) and a new face (F, b, p) follows; a->F keeps
  // the edge id, F-p and F->b are new edges.
  const int f = h / 3;
  const int nh = 3 * f + (h % 3 + 1) % 3, ph = 3 * f + (h % 3 + 2) % 3; // b->p, p->a
  const int a = this->From(h), b = this->To(h), p = this->From(ph);
  const int eab = this->Edges[h], ebp = this->Edges[nh], epa = this->Edges[ph];
  const double l = this->Lengths[eab], lap = this->Lengths[epa], lbp = this->Lengths[ebp];
  const double foot = (l * l + lap * lap - lbp * lbp) / (2.0 * l);
  const double x = std::min(std::max(foot, 1e-6 * l), (1.0 - 1e-6) * l);
  const double height = 0.5 * FourTimesArea(l, lap, lbp) / l;
  const int v = this->NumberOfVertices();
  this->Insertions.push_back({ a, b, x / l });
  ++this->Inserted;
  const int eFp = static_cast<int>(this->Lengths.size()), eFb = eFp + 1;
  this->Lengths[eab] = x;
  this->Lengths.push_back(std::hypot(foot - x, height));
  this->Lengths.push_back(l - x);

  const int g = static_cast<int>(this->Faces.size());
  const int twinBP = this->Twins[nh], twinPA = this->Twins[ph];
  const double signAB = this->Signposts[h], signBP = this->Signposts[nh];
  const double signPA = this->Signposts[ph];
  this->Faces[f] = { a, v, p };
  this->Faces.push_back({ v, b, p });
  this->Twins.resize(3 * (g + 1));
  this->Edges.resize(3 * (g + 1));
  this->Angles.resize(3 * (g + 1));
  this->Signposts.resize(3 * (g + 1));
  this->Changed.push_back(1);
  auto set = [this](int half, int twin, int edge, double signpost) {
    this->Twins[half] = twin;
    if (twin >= 0)
    {
      this->Twins[twin] = half;
    }
    this->Edges[half] = edge;
    this->EdgeHalfEdges[edge] = half;
    this->Signposts[half] = signpost;
  };
  this->EdgeHalfEdges.resize(eFb + 1);
  set(3 * f, -1, eab, signAB);         // a->F: the direction of a->b
  set(3 * f + 1, 3 * g + 2, eFp, 0.0); // F->p: below
  set(3 * f + 2, twinPA, epa, signPA); // p->a
  set(3 * g, -1, eFb, 0.0);            // F->b: F's first spoke
  set(3 * g + 1, twinBP, ebp, signBP); // b->p
  set(3 * g + 2, 3 * f + 1, eFp, 0.0); // p->F: below
  this->EdgeHalfEdges[eFp] = 3 * f + 1;
  this->SetCornerAngles(f);
  this->SetCornerAngles(g);
  // F->p follows F->b by the angle at F in (F, b, p); p->F follows p->a by
  // the angle at p in (a, F, p), whose corner 2 is p.
  this->Signposts[3 * f + 1] = this->Angles[3 * g];
  this->Signposts[3 * g + 2] = this->WrapAt(p, signPA + this->Angles[3 * f + 2]);
  for (int e : { ebp, epa, eFp })
  {
    this->Enqueue(e, pending, queued);
  }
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
  edge.AngleB = t >= 0 ? this->Signposts[t] : this->AngleSum(edge.B);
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
