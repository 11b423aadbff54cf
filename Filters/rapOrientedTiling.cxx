#include "rapOrientedTiling.h"

#include <chrono>
#include <cmath>

namespace rap
{

namespace
{
constexpr double kTwoPi = 6.28318530717958647692;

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
  if (!this->Orient.Compute(mesh, directions, options.Orient, error))
  {
    return false;
  }
  const int n = this->Orient.Symmetry();
  const int nf = mesh.NumberOfFaces();
  const int nv = mesh.NumberOfVertices();
  const std::vector<Vec3>& representative = directions;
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
      this->Indices[f] = static_cast<int>(std::lround(turn / kTwoPi));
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
  this->OrientSeconds = Since(start);
  this->StripeSeconds = this->CoordinateSeconds = this->FlowSeconds = 0.0;
  this->UV.clear();
  if (options.FieldAligned)
  {
    start = std::chrono::steady_clock::now();
    if (!this->ComputeStripes(mesh, options, error))
    {
      return false;
    }
    this->StripeSeconds = Since(start);
    start = std::chrono::steady_clock::now();
    this->UV.resize(nf);
    this->ComputeCoordinates(mesh, parallelFor, false);
    this->CoordinateSeconds = Since(start);
  }

  // The motion: each patterned face's tile direction turned by FlowRegions.
  start = std::chrono::steady_clock::now();
  std::vector<Vec3> tiles(nf, Vec3::Zero());
  std::vector<char> holes(this->Singular.begin(), this->Singular.end());
  parallelFor(nf, [&](int first, int last) {
    for (int f = first; f < last; ++f)
    {
      const int r = this->References[f];
      tiles[f] = this->Orient.Direction(mesh, mesh.Face(f)[r], this->Orient.CornerBranch(f, r));
    }
  });
  FlowRegions::Options flow = options.Flow;
  flow.Symmetry = n;
  if (!this->Flow.Compute(mesh, tiles, holes, directions, curveEdges, flow, error))
  {
    return false;
  }
  this->FlowSeconds = Since(start);
  if (options.FieldAligned)
  {
    start = std::chrono::steady_clock::now();
    this->ComputeCoordinates(mesh, parallelFor, true);
    this->CoordinateSeconds += Since(start);
  }
  // A vertex moves as its first patterned fan face does (a singular face's
  // corners need not agree with their neighbours), in its own branch closest
  // to that face's motion (its corner's branch may differ next to a cut).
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
  return true;
}

bool OrientedTiling::ComputeStripes(
  const SurfaceMesh& mesh, const Options& options, std::string& error)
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
  return this->Stripes.Compute(mesh, oriented, turns, skip, options.Stripes, error);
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
      if (!this->Stripes.FaceCoordinates(mesh, f, r, q, this->UV[f]))
      {
        this->Singular[f] = 1;
      }
    }
  });
}

int OrientedTiling::MotionBranch(int f, int k) const
{
  const int n = this->Orient.Symmetry();
  return (this->Orient.CornerBranch(f, k) + this->Flow.FaceTurn(f)) % n;
}

Vec3 OrientedTiling::FaceDirection(const SurfaceMesh& mesh, int f) const
{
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
