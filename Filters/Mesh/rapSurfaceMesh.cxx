#include "rapSurfaceMesh.h"

#include "rapMath.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace rap
{

namespace
{
double AngleBetween(const Vec3& a, const Vec3& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Insertion sort of one bucket of (larger vertex, half-edge) keys: buckets
// hold about six half-edges.
void SortBucket(std::vector<std::pair<int, int>>& bucket)
{
  for (size_t i = 1; i < bucket.size(); ++i)
  {
    const std::pair<int, int> key = bucket[i];
    size_t j = i;
    for (; j > 0 && key < bucket[j - 1]; --j)
    {
      bucket[j] = bucket[j - 1];
    }
    bucket[j] = key;
  }
}
}

double WrapAngle(double a)
{
  a = std::fmod(a, rap::TwoPi);
  if (a <= -rap::Pi)
  {
    a += rap::TwoPi;
  }
  else if (a > rap::Pi)
  {
    a -= rap::TwoPi;
  }
  return a;
}

bool SurfaceMesh::Build(std::vector<Vec3> points, std::vector<Triangle> triangles,
  std::string& error, BuildLevel level)
{
  *this = SurfaceMesh();
  this->Points = std::move(points);
  const int nv = static_cast<int>(this->Points.size());
  for (int v = 0; v < nv; ++v)
  {
    if (!this->Points[v].allFinite())
    {
      error = "point " + std::to_string(v) + " has a NaN or infinite coordinate";
      return false;
    }
  }

  // Drop triangles that have no area: their cotangent weights do not exist.
  double diag2 = 0.0;
  if (nv > 0)
  {
    Vec3 lo = this->Points[0], hi = this->Points[0];
    for (const Vec3& p : this->Points)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    diag2 = (hi - lo).squaredNorm();
  }
  // Compact the kept triangles in place (triangles is our own copy) rather
  // than copy them: big meshes pay for every page they touch.
  const size_t given = triangles.size();
  ReserveFresh(this->FaceOrigin, given);
  size_t kept = 0;
  for (size_t t = 0; t < given; ++t)
  {
    const Triangle tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] < 0 || tri[k] >= nv)
      {
        error = "triangle " + std::to_string(t) + " refers to point " + std::to_string(tri[k]) +
          ", which does not exist";
        return false;
      }
    }
    bool degenerate = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if (!degenerate)
    {
      const Vec3& a = this->Points[tri[0]];
      const Vec3& b = this->Points[tri[1]];
      const Vec3& c = this->Points[tri[2]];
      const double twiceArea = (b - a).cross(c - a).norm();
      const double longest =
        std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
      degenerate = !(twiceArea > 1e-12 * longest) || !(twiceArea > 1e-24 * diag2);
    }
    if (degenerate)
    {
      ++this->NumberDropped;
      continue;
    }
    triangles[kept++] = tri;
    this->FaceOrigin.push_back(static_cast<int>(t));
  }
  triangles.resize(kept);
  this->Triangles = std::move(triangles);
  if (this->Triangles.empty())
  {
    error = given == 0 ? "the mesh has no triangles" : "every triangle of the mesh has zero area";
    return false;
  }
  if (!this->BuildConnectivity(error) || !this->OrientConsistently(error) ||
    !this->BuildFans(error))
  {
    return false;
  }
  this->BuildFaceGeometry();
  this->Level = BuildLevel::Topology;
  if (level == BuildLevel::Full)
  {
    this->CompleteGeometry();
  }
  return true;
}

void SurfaceMesh::CompleteGeometry()
{
  if (this->Level != BuildLevel::Full)
  {
    this->BuildVertexGeometry();
    this->Level = BuildLevel::Full;
  }
}

bool SurfaceMesh::MovePoints(std::vector<Vec3> points)
{
  if (points.size() != this->Points.size())
  {
    return false;
  }
  this->Points = std::move(points);
  this->BuildFaceGeometry();
  if (this->Level == BuildLevel::Full)
  {
    this->BuildVertexGeometry();
  }
  return true;
}

bool SurfaceMesh::BuildConnectivity(std::string& error)
{
  const int nf = this->NumberOfFaces();
  const int nh = 3 * nf;
  const int nv = static_cast<int>(this->Points.size());
  // Pair half-edges by their undirected edge without a hash map: bucket them
  // by their smaller vertex (a counting sort keeps h ascending), then order
  // each (small) bucket by the larger vertex. Edges are numbered in
  // (smaller, larger, h) order. One int array of half-edges instead of
  // sorting (key, h) pairs: big meshes pay for every page they touch.
  BigVector<int> start;
  AssignFresh(start, nv + 1, 0);
  for (const Triangle& t : this->Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  BigVector<int> order;
  ResizeFresh(order, nh);
  {
    // start[a] is the fill position of bucket a; afterwards it is the end of
    // bucket a, which is the start of bucket a + 1: shift back by one.
    for (int f = 0; f < nf; ++f)
    {
      const Triangle& t = this->Triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        order[start[std::min(t[k], t[(k + 1) % 3])]++] = 3 * f + k;
      }
    }
    for (int a = nv; a > 0; --a)
    {
      start[a] = start[a - 1];
    }
    start[0] = 0;
  }
  AssignFresh(this->HalfEdgeTwin, nh, -1);
  ResizeFresh(this->HalfEdgeEdge, nh);
  this->EdgeHalfEdge.clear();
  ReserveFresh(this->EdgeHalfEdge, nh / 2 + nv);
  return this->PairEdges(start, order, error);
}

bool SurfaceMesh::PairEdges(
  const BigVector<int>& start, const BigVector<int>& order, std::string& error)
{
  // Each bucket is sorted on a local copy of (larger vertex, h) keys, so the
  // comparisons read no triangles.
  const int nv = static_cast<int>(this->Points.size());
  std::vector<std::pair<int, int>> bucket;
  for (int a = 0; a < nv; ++a)
  {
    const int begin = start[a], end = start[a + 1];
    bucket.clear();
    for (int i = begin; i < end; ++i)
    {
      const int h = order[i];
      bucket.emplace_back(std::max(this->From(h), this->To(h)), h);
    }
    SortBucket(bucket);
    for (size_t i = 0; i < bucket.size();)
    {
      size_t j = i + 1;
      while (j < bucket.size() && bucket[j].first == bucket[i].first)
      {
        ++j;
      }
      const int h = bucket[i].second;
      if (j - i > 2)
      {
        error = "non-manifold edge between points " + std::to_string(this->From(h)) + " and " +
          std::to_string(this->To(h)) + ": " + std::to_string(j - i) + " triangles share it";
        return false;
      }
      const int e = static_cast<int>(this->EdgeHalfEdge.size());
      this->EdgeHalfEdge.push_back(h);
      this->HalfEdgeEdge[h] = e;
      if (j - i == 2)
      {
        const int g = bucket[i + 1].second;
        this->HalfEdgeTwin[h] = g;
        this->HalfEdgeTwin[g] = h;
        this->HalfEdgeEdge[g] = e;
      }
      i = j;
    }
  }
  return true;
}

bool SurfaceMesh::OrientConsistently(std::string& error)
{
  const int nf = this->NumberOfFaces();
  // flip[f]: 0 keep, 1 flip, -1 not visited. Two faces are consistent when their
  // shared half-edges run in opposite directions.
  BigVector<int> flip;
  AssignFresh(flip, nf, -1);
  std::vector<int> stack;
  std::vector<int> component;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    component.clear();
    flip[seed] = 0;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      component.push_back(f);
      for (int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k;
        const int t = this->HalfEdgeTwin[h];
        if (t < 0)
        {
          continue;
        }
        const int g = t / 3;
        const int same = this->From(h) == this->From(t) ? 1 : 0;
        const int want = flip[f] ^ same;
        if (flip[g] < 0)
        {
          flip[g] = want;
          stack.push_back(g);
        }
        else if (flip[g] != want)
        {
          error = "the surface is not orientable (a Moebius-like band around triangle " +
            std::to_string(this->FaceOrigin[f]) + ")";
          return false;
        }
      }
    }
    // Keep the orientation most of the component's triangles already have.
    const size_t flipped =
      std::count_if(component.begin(), component.end(), [&](int f) { return flip[f] == 1; });
    if (2 * flipped > component.size())
    {
      for (int f : component)
      {
        flip[f] ^= 1;
      }
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    if (flip[f] == 1)
    {
      std::swap(this->Triangles[f][1], this->Triangles[f][2]);
      ++this->NumberFlipped;
    }
  }
  return this->NumberFlipped == 0 || this->BuildConnectivity(error);
}

bool SurfaceMesh::BuildFans(std::string& error)
{
  const int nv = this->NumberOfVertices();
  const int nh = 3 * this->NumberOfFaces();
  // Per vertex: its outgoing half-edges (counted in SpokeStart), the first
  // of them (the fan of an interior vertex starts there) and its outgoing
  // boundary half-edges (where the fan of a boundary vertex starts; Boundary
  // counts them, saturating). No table of outgoing half-edges is needed: the
  // fan is walked through the twins.
  AssignFresh(this->Boundary, nv, char(0));
  AssignFresh(this->SpokeStart, nv + 1, 0);
  BigVector<int> fanStart;
  AssignFresh(fanStart, nv, -1);
  for (int h = 0; h < nh; ++h)
  {
    const int v = this->From(h);
    ++this->SpokeStart[v + 1];
    if (fanStart[v] < 0)
    {
      fanStart[v] = h;
    }
    if (this->HalfEdgeTwin[h] < 0)
    {
      fanStart[v] = h;
      if (this->Boundary[v] < 2)
      {
        ++this->Boundary[v];
      }
    }
  }
  // SpokeStart[v + 1] holds v's outgoing count: one spoke per outgoing
  // half-edge, one more on the boundary.
  for (int v = 0; v < nv; ++v)
  {
    const int count = this->SpokeStart[v + 1];
    this->NumberIsolated += count == 0 ? 1 : 0;
    this->SpokeStart[v + 1] = this->SpokeStart[v] + count + this->Boundary[v];
  }
  ResizeFresh(this->SpokeVertex, this->SpokeStart[nv]);
  ResizeFresh(this->SpokeFaceIds, this->SpokeStart[nv]);
  for (int v = 0; v < nv; ++v)
  {
    if (this->Boundary[v] > 1)
    {
      int boundaryStarts = 0;
      for (int h = 0; h < nh; ++h)
      {
        boundaryStarts += this->From(h) == v && this->HalfEdgeTwin[h] < 0 ? 1 : 0;
      }
      error = "non-manifold vertex " + std::to_string(v) + ": its triangles form " +
        std::to_string(boundaryStarts) + " separate fans";
      return false;
    }
    if (!this->WalkFan(v, fanStart[v], error))
    {
      return false;
    }
  }
  return true;
}

// Inline: called once a vertex (the class is exported, so a plain call would go
// through the PLT).
inline bool SurfaceMesh::WalkFan(int v, int start, std::string& error)
{
  const int begin = this->SpokeStart[v];
  const int count = this->SpokeStart[v + 1] - begin - this->Boundary[v];
  if (count == 0)
  {
    return true;
  }
  int h = start;
  int last = -1;
  int size = 0;
  do
  {
    if (size < count)
    {
      this->SpokeVertex[begin + size] = this->To(h);
      this->SpokeFaceIds[begin + size] = FaceOf(h);
    }
    ++size;
    const int back = this->HalfEdgeTwin[Prev(h)];
    if (back < 0)
    {
      last = Prev(h);
      break;
    }
    h = back;
  } while (h != start && size <= count);
  // A boundary vertex's walk ends on its incoming boundary edge, an
  // interior one's back at its start (see OrientConsistently: every
  // interior edge has one half-edge each way).
  if (size != count || (last >= 0) != (this->Boundary[v] != 0))
  {
    error = "non-manifold vertex " + std::to_string(v) +
      ": its triangles do not form one fan around it";
    return false;
  }
  if (last >= 0)
  {
    this->SpokeVertex[begin + count] = this->From(last);
    this->SpokeFaceIds[begin + count] = -1;
  }
  return true;
}

void SurfaceMesh::BuildFaceGeometry()
{
  const int nf = this->NumberOfFaces();
  ResizeFresh(this->FaceNormals, nf);
  ResizeFresh(this->FaceAreas, nf);
  double edgeSum = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    const Triangle& t = this->Triangles[f];
    const Vec3 n = (this->Points[t[1]] - this->Points[t[0]])
                     .cross(this->Points[t[2]] - this->Points[t[0]]);
    this->FaceAreas[f] = 0.5 * n.norm();
    this->FaceNormals[f] = n.normalized();
    for (int k = 0; k < 3; ++k)
    {
      edgeSum += (this->Points[t[(k + 1) % 3]] - this->Points[t[k]]).norm();
    }
  }
  this->MeanEdge = edgeSum / (3.0 * nf);
}

void SurfaceMesh::BuildVertexGeometry()
{
  const int nv = this->NumberOfVertices();
  const int nf = this->NumberOfFaces();
  ResizeFresh(this->CornerAngles, 3 * nf);
  AssignFresh(this->EdgeCotanWeights, this->EdgeHalfEdge.size(), 0.0);
  for (int f = 0; f < nf; ++f)
  {
    const Triangle& t = this->Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& p = this->Points[t[k]];
      const Vec3 a = this->Points[t[(k + 1) % 3]] - p;
      const Vec3 b = this->Points[t[(k + 2) % 3]] - p;
      this->CornerAngles[3 * f + k] = AngleBetween(a, b);
      // Corner k is opposite half-edge (k + 1) % 3.
      this->EdgeCotanWeights[this->HalfEdgeEdge[3 * f + (k + 1) % 3]] +=
        0.5 * (a.dot(b) / a.cross(b).norm());
    }
  }

  AssignFresh(this->VertexNormals, nv, Vec3(Vec3::Zero()));
  AssignFresh(this->VertexAreas, nv, 0.0);
  AssignFresh(this->AngleSums, nv, 0.0);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = this->Triangles[f][k];
      this->VertexNormals[v] += this->CornerAngles[3 * f + k] * this->FaceNormals[f];
      this->VertexAreas[v] += this->FaceAreas[f] / 3.0;
      this->AngleSums[v] += this->CornerAngles[3 * f + k];
    }
  }
  AssignFresh(this->AngleScales, nv, 1.0);
  AssignFresh(this->SpokeTheta, this->SpokeVertex.size(), 0.0);
  AssignFresh(this->SpokePsi, this->SpokeVertex.size(), 0.0);
  for (int v = 0; v < nv; ++v)
  {
    const double norm = this->VertexNormals[v].norm();
    this->VertexNormals[v] = norm > 0.0 ? Vec3(this->VertexNormals[v] / norm) : Vec3::UnitZ();
    if (this->IsUsedVertex(v))
    {
      this->BuildSpokeAngles(v);
    }
  }
}

// Inline: called once a vertex (the class is exported, so a plain call would go
// through the PLT).
inline void SurfaceMesh::BuildSpokeAngles(int v)
{
  const double s = (this->Boundary[v] ? rap::Pi : rap::TwoPi) / this->AngleSums[v];
  this->AngleScales[v] = s;
  double theta = 0.0;
  const int begin = this->SpokeStart[v];
  for (int k = 0; k < this->NumberOfSpokes(v); ++k)
  {
    this->SpokeTheta[begin + k] = theta;
    const int f = this->SpokeFaceIds[begin + k];
    if (f >= 0)
    {
      const Triangle& t = this->Triangles[f];
      const int corner = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      theta += s * this->CornerAngles[3 * f + corner];
    }
  }
  // Angles of the spokes projected to the tangent plane, increasing. A fan
  // that folds over itself in projection falls back to the frame angles,
  // which keeps the direction maps bijective.
  Vec3 b1, b2;
  this->TangentBasis(v, b1, b2);
  bool monotone = true;
  double previous = 0.0;
  for (int k = 0; k < this->NumberOfSpokes(v); ++k)
  {
    const Vec3 e = this->Points[this->Spoke(v, k)] - this->Points[v];
    double psi = std::atan2(e.dot(b2), e.dot(b1));
    if (psi < 0.0)
    {
      psi += rap::TwoPi;
    }
    if (k == 0)
    {
      psi = 0.0;
    }
    else if (!(psi > previous))
    {
      monotone = false;
    }
    this->SpokePsi[begin + k] = psi;
    previous = psi;
  }
  if (!monotone)
  {
    for (int k = 0; k < this->NumberOfSpokes(v); ++k)
    {
      this->SpokePsi[begin + k] = this->SpokeTheta[begin + k];
    }
  }
}

int SurfaceMesh::NumberOfBoundaryEdges() const
{
  return static_cast<int>(
    std::count(this->HalfEdgeTwin.begin(), this->HalfEdgeTwin.end(), -1));
}

int SurfaceMesh::EulerCharacteristic() const
{
  int used = 0;
  for (int v = 0; v < this->NumberOfVertices(); ++v)
  {
    used += this->IsUsedVertex(v) ? 1 : 0;
  }
  return used - this->NumberOfEdges() + this->NumberOfFaces();
}

int SurfaceMesh::FaceComponents(std::vector<int>& faceComponent) const
{
  const int nf = this->NumberOfFaces();
  faceComponent.assign(nf, -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (faceComponent[seed] >= 0)
    {
      continue;
    }
    faceComponent[seed] = count;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int t = this->HalfEdgeTwin[3 * f + k];
        if (t >= 0 && faceComponent[t / 3] < 0)
        {
          faceComponent[t / 3] = count;
          stack.push_back(t / 3);
        }
      }
    }
    ++count;
  }
  return count;
}

int SurfaceMesh::FindHalfEdge(int a, int b) const
{
  const int k = this->SpokeIndex(a, b);
  if (k < 0)
  {
    return -1;
  }
  const int f = this->SpokeFace(a, k);
  if (f >= 0)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (this->From(3 * f + c) == a && this->To(3 * f + c) == b)
      {
        return 3 * f + c;
      }
    }
  }
  return -1;
}

int SurfaceMesh::SpokeIndex(int v, int w) const
{
  for (int k = 0; k < this->NumberOfSpokes(v); ++k)
  {
    if (this->Spoke(v, k) == w)
    {
      return k;
    }
  }
  return -1;
}

double SurfaceMesh::BoundsDiagonal() const
{
  if (this->Points.empty())
  {
    return 0.0;
  }
  Vec3 lo = this->Points[0], hi = this->Points[0];
  for (const Vec3& p : this->Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

void SurfaceMesh::TangentBasis(int v, Vec3& b1, Vec3& b2) const
{
  const Vec3& n = this->VertexNormals[v];
  b1 = this->Points[this->Spoke(v, 0)] - this->Points[v];
  b1 = (b1 - b1.dot(n) * n).normalized();
  b2 = n.cross(b1);
}

bool SurfaceMesh::DirectionAngle(int v, const Vec3& direction, double& angle) const
{
  if (!this->IsUsedVertex(v))
  {
    return false;
  }
  Vec3 b1, b2;
  this->TangentBasis(v, b1, b2);
  const double x = direction.dot(b1), y = direction.dot(b2);
  // |(x, y)| > 1e-12 |direction|, squared: std::hypot's care for overflow
  // costs more than the rest of this test on every vertex of a field.
  if (!(x * x + y * y > 1e-24 * direction.squaredNorm()))
  {
    return false;
  }
  const int begin = this->SpokeStart[v];
  const int spokes = this->NumberOfSpokes(v);
  const bool boundary = this->Boundary[v] != 0;
  const double thetaEnd = boundary ? rap::Pi : rap::TwoPi;
  // Piecewise-linear map from the tangent-plane angle psi of the projected
  // spokes to the intrinsic frame angle theta: spokes map exactly, and
  // DirectionVector is its exact inverse.
  auto toFrame = [&](double psi, double& out) -> bool {
    for (int k = 0; k < spokes; ++k)
    {
      const double p0 = this->SpokePsi[begin + k];
      const double p1 = k + 1 < spokes ? this->SpokePsi[begin + k + 1] : rap::TwoPi;
      const double t0 = this->SpokeTheta[begin + k];
      const double t1 = k + 1 < spokes ? this->SpokeTheta[begin + k + 1] : thetaEnd;
      if (boundary && k + 1 == spokes)
      {
        return false; // the gap outside a boundary fan
      }
      if (psi >= p0 && psi <= p1)
      {
        out = t0 + (p1 > p0 ? (psi - p0) / (p1 - p0) : 0.0) * (t1 - t0);
        return true;
      }
    }
    return false;
  };
  double psi = std::atan2(y, x);
  if (psi < 0.0)
  {
    psi += rap::TwoPi;
  }
  double phi = 0.0;
  if (!toFrame(psi, phi))
  {
    // Boundary gap: the opposite direction lies in the fan (or use the
    // nearer end of the fan when the fan is narrower than a half turn).
    const double opposite = psi >= rap::Pi ? psi - rap::Pi : psi + rap::Pi;
    if (toFrame(opposite, phi))
    {
      phi += rap::Pi;
    }
    else
    {
      const double last = this->SpokePsi[begin + spokes - 1];
      phi = (psi - last < rap::TwoPi - psi) ? rap::Pi : 0.0;
    }
  }
  angle = std::fmod(phi, rap::TwoPi);
  if (angle < 0.0)
  {
    angle += rap::TwoPi;
  }
  return true;
}

Vec3 SurfaceMesh::DirectionVector(int v, double angle) const
{
  if (!this->IsUsedVertex(v))
  {
    return Vec3::UnitX();
  }
  double a = std::fmod(angle, rap::TwoPi);
  if (a < 0.0)
  {
    a += rap::TwoPi;
  }
  double sign = 1.0;
  const bool boundary = this->Boundary[v] != 0;
  if (boundary && a > rap::Pi)
  {
    a -= rap::Pi;
    sign = -1.0;
  }
  const int begin = this->SpokeStart[v];
  const int spokes = this->NumberOfSpokes(v);
  const double thetaEnd = boundary ? rap::Pi : rap::TwoPi;
  const int sectors = boundary ? spokes - 1 : spokes;
  double psi = 0.0;
  for (int k = 0; k < sectors; ++k)
  {
    const double t0 = this->SpokeTheta[begin + k];
    const double t1 = k + 1 < spokes ? this->SpokeTheta[begin + k + 1] : thetaEnd;
    if (a <= t1 || k + 1 == sectors)
    {
      const double p0 = this->SpokePsi[begin + k];
      const double p1 = k + 1 < spokes ? this->SpokePsi[begin + k + 1] : rap::TwoPi;
      psi = p0 + (t1 > t0 ? (a - t0) / (t1 - t0) : 0.0) * (p1 - p0);
      break;
    }
  }
  Vec3 b1, b2;
  this->TangentBasis(v, b1, b2);
  return sign * (std::cos(psi) * b1 + std::sin(psi) * b2);
}

double SurfaceMesh::TransportAngle(int h) const
{
  const int i = this->From(h);
  const int j = this->To(h);
  const double thetaIJ = this->SpokeAngle(i, this->SpokeIndex(i, j));
  const double thetaJI = this->SpokeAngle(j, this->SpokeIndex(j, i));
  return thetaJI + rap::Pi - thetaIJ;
}

int SurfaceMesh::FaceIndex(int f, const std::vector<std::complex<double>>& z, int symmetry) const
{
  // Holonomy of the face: sum of s_v * alpha_v - pi (derivation in algorithms.md).
  double holonomy = -rap::Pi;
  double jumps = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const int v = this->Triangles[f][k];
    holonomy += this->AngleScales[v] * this->CornerAngles[3 * f + k];
    const int h = 3 * f + k;
    const int j = this->To(h);
    jumps += WrapAngle(std::arg(z[j]) - std::arg(z[v]) - symmetry * this->TransportAngle(h));
  }
  return static_cast<int>(std::lround((jumps + symmetry * holonomy) / rap::TwoPi));
}

} // namespace rap
