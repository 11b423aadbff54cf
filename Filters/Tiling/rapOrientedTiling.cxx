#include "rapOrientedTiling.h"

#include "rapMath.h"

#include <chrono>
#include <cmath>
#include <future>
#include <numeric>

namespace rap
{

namespace
{

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

bool OrientedTiling::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
  const std::vector<signed char>& curveEdges, const Options& options, std::string& error,
  const ParallelFor& parallelFor)
{
  auto start = std::chrono::steady_clock::now();
  // Nothing of the last Compute may show through: the vertex motion below
  // reads PatternFace, which is each face itself until FillStripeWindings
  // (a second Compute on another field used to see the last one's sources).
  this->Source.clear();
  if (!this->Orient.Compute(mesh, directions, options.Orient, error))
  {
    return false;
  }
  const int n = this->Orient.Symmetry();
  const int nf = mesh.NumberOfFaces();
  this->ClassifyFaces(mesh, directions, parallelFor);
  this->MarkNearSingular(mesh);
  this->OrientSeconds = Since(start);
  this->StripeSeconds = this->CoordinateSeconds = this->FlowSeconds = 0.0;
  this->UV.clear();

  // The motion: each patterned face's tile direction turned by FlowRegions.
  // The regions read only the orientation (the tiles' directions, the
  // field's singular faces as holes), not the stripes, so they are found on
  // a thread of their own while the stripes solve: each is mostly one serial
  // search or solve, and together they were half of vtkRAPOrient's time.
  std::vector<Vec3> tiles(nf, Vec3::Zero());
  const std::vector<char> holes(this->Singular.begin(), this->Singular.end());
  parallelFor(nf, [&](int first, int last) {
    for (int f = first; f < last; ++f)
    {
      const int r = this->References[f];
      tiles[f] = this->Orient.Direction(mesh, mesh.Face(f)[r], this->Orient.CornerBranch(f, r));
    }
  });
  FlowRegions::Options flow = options.Flow;
  flow.Symmetry = n;
  std::string flowError;
  std::future<bool> regions = std::async(std::launch::async, [&]() {
    const auto flowStart = std::chrono::steady_clock::now();
    const bool found =
      this->Flow.Compute(mesh, tiles, holes, directions, curveEdges, flow, flowError, parallelFor);
    this->FlowSeconds = Since(flowStart);
    return found;
  });
  bool striped = true;
  if (options.FieldAligned)
  {
    start = std::chrono::steady_clock::now();
    striped = this->ComputeStripes(mesh, options, error, parallelFor);
    this->StripeSeconds = Since(start);
    if (striped)
    {
      start = std::chrono::steady_clock::now();
      this->UV.resize(nf);
      this->ComputeCoordinates(mesh, parallelFor, false);
      this->CoordinateSeconds = Since(start);
    }
  }
  if (!regions.get() || !striped)
  {
    error = striped ? flowError : error;
    return false;
  }
  if (options.FieldAligned)
  {
    start = std::chrono::steady_clock::now();
    this->ComputeCoordinates(mesh, parallelFor, true);
    this->CoordinateSeconds += Since(start);
  }
  this->ComputeVertexMotion(mesh);
  this->Source.resize(nf);
  std::iota(this->Source.begin(), this->Source.end(), 0);
  if (options.FieldAligned)
  {
    this->FillStripeWindings(mesh);
  }
  return true;
}

// Per face: its field index (in the face's own plane), whether it is
// singular, and the corner whose branch most of the others agree with.
void OrientedTiling::ClassifyFaces(
  const SurfaceMesh& mesh, const std::vector<Vec3>& representative, const ParallelFor& parallelFor)
{
  const int n = this->Orient.Symmetry();
  const int nf = mesh.NumberOfFaces();
  this->Indices.resize(nf);
  this->References.resize(nf);
  this->Singular.assign(nf, 0);
  // Faces are independent here and below (each writes its own entries), so
  // any split of the range by parallelFor gives the same result.
  parallelFor(nf, [&](int first, int last) {
    for (int f = first; f < last; ++f)
    {
      // Index around the face, with the directions compared in its own plane
      // (free of the vertex frames' boundary straightening).
      const Triangle& t = mesh.Face(f);
      const Vec3 e1 = (mesh.Point(t[1]) - mesh.Point(t[0])).normalized();
      const Vec3 e2 = mesh.FaceNormal(f).cross(e1);
      double angle[3];
      for (int k = 0; k < 3; ++k)
      {
        const Vec3& a = representative[t[k]];
        angle[k] = std::atan2(a.dot(e2), a.dot(e1));
      }
      double turn = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        turn += WrapAngle(n * (angle[(k + 1) % 3] - angle[k]));
      }
      this->Indices[f] = static_cast<int>(std::lround(turn / rap::TwoPi));
      this->Singular[f] = this->Indices[f] != 0 || this->Orient.IsBranchFace(f);
      // The corner that agrees with most others across the face's edges.
      int best = 0, bestCount = -1;
      for (int r = 0; r < 3; ++r)
      {
        int count = 0;
        for (int d = 1; d < 3; ++d)
        {
          const int c = (r + d) % 3;
          // Branch at r continued along the face to c.
          const int along = d == 1 ? this->Orient.Matching(3 * f + r)
                                   : n - this->Orient.Matching(3 * f + c);
          count +=
            (this->Orient.CornerBranch(f, r) + along - this->Orient.CornerBranch(f, c)) % n == 0;
        }
        if (count > bestCount)
        {
          best = r;
          bestCount = count;
        }
      }
      this->References[f] = best;
    }
  });
}

// Faces that share a vertex with a singularity of the field (where it turns
// as fast as across a jump): they keep their corners' own stripes.
void OrientedTiling::MarkNearSingular(const SurfaceMesh& mesh)
{
  const int nf = mesh.NumberOfFaces();
  std::vector<char> vertexNear(mesh.NumberOfVertices(), 0);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3 && this->Singular[f]; ++k)
    {
      vertexNear[mesh.Face(f)[k]] = 1;
    }
  }
  this->NearSingular.assign(this->Singular.size(), 0);
  for (int f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Face(f);
    this->NearSingular[f] = vertexNear[t[0]] || vertexNear[t[1]] || vertexNear[t[2]];
  }
}

// A vertex moves as its first patterned fan face does (a singular face's
// corners need not agree with their neighbours), in its own branch closest to
// that face's motion (its corner's branch may differ next to a cut).
void OrientedTiling::ComputeVertexMotion(const SurfaceMesh& mesh)
{
  const int n = this->Orient.Symmetry();
  const int nv = mesh.NumberOfVertices();
  this->VertexMotion.assign(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    const int faces = mesh.IsUsedVertex(v) ? mesh.NumberOfFanFaces(v) : 0;
    int f = faces > 0 ? mesh.SpokeFace(v, 0) : -1;
    for (int k = 0; k < faces && this->Singular[f]; ++k)
    {
      f = this->Singular[mesh.SpokeFace(v, k)] ? f : mesh.SpokeFace(v, k);
    }
    if (f >= 0)
    {
      const Vec3 motion = this->FaceDirection(mesh, f);
      double best = -HUGE_VAL;
      for (int b = 0; b < n; ++b)
      {
        const double d = this->Orient.Direction(mesh, v, b).dot(motion);
        if (d > best)
        {
          best = d;
          this->VertexMotion[v] = b;
        }
      }
    }
  }
}

// The patterned neighbour whose stripes face f continues (edge: f's edge
// to it), or -1: the lowest-index one that moves as f itself does (f's own
// region's motion); else, where the patterned neighbours all move alike, the
// lowest-index one (a face between neighbours that move different ways, on a
// curve or a cut, and moving like none of them, keeps no pattern). Motions
// are compared in the neighbour's plane (across a crease too).
int OrientedTiling::WindingSource(const SurfaceMesh& mesh, int f, int& edge) const
{
  auto alike = [&](const Vec3& a, int from, int g) {
    return TurnIntoPlane(a, mesh.FaceNormal(from), mesh.FaceNormal(g))
             .dot(this->FaceDirection(mesh, g)) > 0.0;
  };
  const Vec3 own = this->FaceDirection(mesh, f);
  int best = -1, lowest = -1, lowestEdge = -1;
  for (int k = 0; k < 3; ++k)
  {
    const int twin = mesh.Twin(3 * f + k);
    const int g = twin >= 0 ? SurfaceMesh::FaceOf(twin) : -1;
    if (g < 0 || this->Singular[g])
    {
      continue;
    }
    if (lowest < 0 || g < lowest)
    {
      lowest = g;
      lowestEdge = k;
    }
    if ((best < 0 || g < best) && alike(own, f, g))
    {
      best = g;
      edge = k;
    }
  }
  if (best >= 0 || lowest < 0)
  {
    return best;
  }
  for (int k = 0; k < 3; ++k)
  {
    const int twin = mesh.Twin(3 * f + k);
    const int g = twin >= 0 ? SurfaceMesh::FaceOf(twin) : -1;
    if (g >= 0 && !this->Singular[g] && !alike(this->FaceDirection(mesh, g), g, lowest))
    {
      return -1;
    }
  }
  edge = lowestEdge;
  return lowest;
}

void OrientedTiling::FillStripeWindings(const SurfaceMesh& mesh)
{
  // A face where only the stripes wind (the field has a direction and index
  // 0 there) continues the stripes of its patterned neighbour across their
  // shared edge: the neighbour's affine (u, v) at the unfolded third corner.
  // Neighbours are the faces patterned before each pass (WindingSource
  // chooses), so the result does not depend on the order; eight passes reach
  // over small clusters. The seam moves to the face's other two edges.
  const int nf = mesh.NumberOfFaces();
  for (int pass = 0; pass < 8; ++pass)
  {
    std::vector<std::array<int, 3>> fills; // face, its edge, the neighbour
    for (int f = 0; f < nf; ++f)
    {
      if (!this->Singular[f] || this->Indices[f] != 0 || this->Orient.IsBranchFace(f))
      {
        continue;
      }
      int edge = -1;
      const int best = this->WindingSource(mesh, f, edge);
      if (best >= 0)
      {
        fills.push_back({ f, edge, best });
      }
    }
    if (fills.empty())
    {
      break;
    }
    for (const auto& fill : fills)
    {
      const int f = fill[0], k = fill[1], g = fill[2];
      const Triangle& t = mesh.Face(f);
      const Triangle& s = mesh.Face(g);
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      int ja = -1, jb = -1, jd = -1;
      for (int j = 0; j < 3; ++j)
      {
        ja = s[j] == a ? j : ja;
        jb = s[j] == b ? j : jb;
        jd = s[j] != a && s[j] != b ? j : jd;
      }
      if (ja < 0 || jb < 0 || jd < 0)
      {
        continue;
      }
      const Vec3 pa = mesh.Point(a);
      const Vec3 ab = mesh.Point(b) - pa, ad = mesh.Point(s[jd]) - pa, ac = mesh.Point(c) - pa;
      const Vec3 e1 = ab.normalized();
      const Vec3 e2 = mesh.FaceNormal(g).cross(e1);
      Eigen::Matrix2d corners; // the neighbour's edges a->b and a->d, in its plane
      corners << ab.norm(), ad.dot(e1), 0.0, ad.dot(e2);
      const double side = ad.dot(e2) >= 0.0 ? 1.0 : -1.0;
      const Eigen::Vector2d unfolded(ac.dot(e1), -side * (ac - ac.dot(e1) * e1).norm());
      if (!(std::abs(corners.determinant()) > 1e-12 * ab.squaredNorm()))
      {
        continue;
      }
      const std::array<Eigen::Vector2d, 3>& uv = this->UV[g];
      Eigen::Matrix2d change;
      change.col(0) = uv[jb] - uv[ja];
      change.col(1) = uv[jd] - uv[ja];
      this->UV[f][k] = uv[ja];
      this->UV[f][(k + 1) % 3] = uv[jb];
      this->UV[f][(k + 2) % 3] = uv[ja] + change * corners.inverse() * unfolded;
      this->Singular[f] = 0;
      this->Source[f] = this->Source[g];
    }
  }
}

bool OrientedTiling::ComputeStripes(const SurfaceMesh& mesh,
  const Options& options,
  std::string& error,
  const ParallelFor& parallelFor)
{
  const int nf = mesh.NumberOfFaces();
  const int nv = mesh.NumberOfVertices();
  const int n = this->Orient.Symmetry();
  // The stripes' inputs, in fresh huge-page memory (ResizeFresh).
  std::vector<Vec3> oriented;
  ResizeFresh(oriented, nv);
  for (int v = 0; v < nv; ++v)
  {
    oriented[v] = this->Orient.OrientedDirection(mesh, v);
  }
  std::vector<int> turns;
  ResizeFresh(turns, 3 * static_cast<size_t>(nf));
  for (int h = 0; h < 3 * nf; ++h)
  {
    turns[h] = this->Orient.OrientedMatching(h) * (4 / n);
  }
  std::vector<char> skip;
  ResizeFresh(skip, nf);
  for (int f = 0; f < nf; ++f)
  {
    skip[f] = this->Orient.IsBranchFace(f);
  }
  // Moved in: the stripes free them before their solves.
  return this->Stripes.Compute(mesh,
    std::move(oriented),
    std::move(turns),
    std::move(skip),
    options.Stripes,
    error,
    parallelFor);
}

void OrientedTiling::ComputeCoordinates(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor, bool motion)
{
  // Before the motion is known (motion false), every face on its tile's own
  // branch, which finds the faces where the stripes wind; then (motion true)
  // the faces whose motion turned, again on the turned branch.
  const int n = this->Orient.Symmetry();
  parallelFor(mesh.NumberOfFaces(), [&](int first, int last) {
    for (int f = first; f < last; ++f)
    {
      const int turn = motion ? this->Flow.FaceTurn(f) : 0;
      if (motion && (turn == 0 || this->Singular[f]))
      {
        continue;
      }
      const int r = this->References[f];
      const int v = mesh.Face(f)[r];
      const int branch = this->Orient.CornerBranch(f, r) + turn;
      const int q = (((branch - this->Orient.VertexBranch(v)) % n + n) % n) * (4 / n);
      if (!this->Stripes.FaceCoordinates(mesh, f, r, q, this->UV[f], !this->NearSingular[f]))
      {
        this->Singular[f] = 1;
      }
    }
  });
}

void OrientedTiling::Release()
{
  // Fresh objects and empty vectors (clear alone keeps the storage).
  this->Orient = Orientation();
  this->Flow = FlowRegions();
  this->Stripes = StripeParameterization();
  BigVector<int>().swap(this->VertexMotion);
  BigVector<int>().swap(this->Indices);
  BigVector<int>().swap(this->References);
  BigVector<char>().swap(this->Singular);
  std::vector<char>().swap(this->NearSingular);
  BigVector<std::array<Eigen::Vector2d, 3>>().swap(this->UV);
  std::vector<int>().swap(this->Source);
}

int OrientedTiling::MotionBranch(int f, int k) const
{
  const int n = this->Orient.Symmetry();
  return (this->Orient.CornerBranch(f, k) + this->Flow.FaceTurn(f)) % n;
}

Vec3 OrientedTiling::FaceDirection(const SurfaceMesh& mesh, int f) const
{
  f = this->PatternFace(f);
  const int r = this->References[f];
  const int v = mesh.Face(f)[r];
  return this->Orient.Direction(mesh, v, this->MotionBranch(f, r));
}

int OrientedTiling::NumberOfSingularFaces() const
{
  int count = 0;
  for (char s : this->Singular)
  {
    count += s != 0;
  }
  return count;
}

} // namespace rap
