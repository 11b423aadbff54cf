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
  const std::vector<char>& curveEdges, const Options& options, std::string& error,
  const ParallelFor& parallelFor)
{
  auto start = std::chrono::steady_clock::now();
  if (!this->Orient.Compute(mesh, directions, curveEdges, options.Orient, error))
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
  this->StripeSeconds = this->CoordinateSeconds = 0.0;
  this->UV.clear();
  if (!options.FieldAligned)
  {
    return true;
  }

  start = std::chrono::steady_clock::now();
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
  if (!this->Stripes.Compute(mesh, oriented, turns, skip, options.Stripes, error))
  {
    return false;
  }
  this->StripeSeconds = Since(start);

  start = std::chrono::steady_clock::now();
  this->UV.resize(nf);
  parallelFor(nf, [&](int first, int last) {
    for (int f = first; f < last; ++f)
    {
      const int r = this->References[f];
      const int v = mesh.Face(f)[r];
      const int q =
        (((this->Orient.CornerBranch(f, r) - this->Orient.VertexBranch(v)) % n + n) % n) * (4 / n);
      if (!this->Stripes.FaceCoordinates(mesh, f, r, q, this->UV[f]))
      {
        this->Singular[f] = 1;
      }
    }
  });
  this->CoordinateSeconds = Since(start);
  return true;
}

Vec3 OrientedTiling::FaceDirection(const SurfaceMesh& mesh, int f) const
{
  const int r = this->References[f];
  const int v = mesh.Face(f)[r];
  return this->Orient.Direction(mesh, v, this->Orient.CornerBranch(f, r));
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
