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

bool OrientedTiling::Compute(const SurfaceMesh& mesh, const std::vector<double>& angles,
  const std::vector<char>& curveEdges, const Options& options, std::string& error)
{
  auto start = std::chrono::steady_clock::now();
  if (!this->Orient.Compute(mesh, angles, curveEdges, options.Orient, error))
  {
    return false;
  }
  const int n = this->Orient.Symmetry();
  const int nf = mesh.NumberOfFaces();
  const int nv = mesh.NumberOfVertices();
  std::vector<std::complex<double>> z(nv);
  for (int v = 0; v < nv; ++v)
  {
    z[v] = std::polar(1.0, n * angles[v]);
  }
  this->Indices.resize(nf);
  this->References.resize(nf);
  this->Singular.assign(nf, 0);
  for (int f = 0; f < nf; ++f)
  {
    this->Indices[f] = mesh.FaceIndex(f, z, n);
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
        count += (this->Orient.CornerBranch(f, r) + along - this->Orient.CornerBranch(f, c)) % n == 0;
      }
      if (count > bestCount)
      {
        best = r;
        bestCount = count;
      }
    }
    this->References[f] = best;
  }
  this->OrientSeconds = Since(start);
  this->StripeSeconds = this->CoordinateSeconds = 0.0;
  this->UV.clear();
  if (!options.FieldAligned)
  {
    return true;
  }

  start = std::chrono::steady_clock::now();
  std::vector<Vec3> directions(nv);
  for (int v = 0; v < nv; ++v)
  {
    directions[v] = mesh.DirectionVector(v, this->Orient.OrientedAngle(v));
  }
  std::vector<int> turns(3 * nf);
  for (int h = 0; h < 3 * nf; ++h)
  {
    turns[h] = this->Orient.OrientedMatching(h) * (4 / n);
  }
  std::vector<char> skip(nf);
  for (int f = 0; f < nf; ++f)
  {
    skip[f] = this->Orient.IsBranchFace(f);
  }
  if (!this->Stripes.Compute(mesh, directions, turns, skip, options.Stripes, error))
  {
    return false;
  }
  this->StripeSeconds = Since(start);

  start = std::chrono::steady_clock::now();
  this->UV.resize(nf);
  for (int f = 0; f < nf; ++f)
  {
    const int r = this->References[f];
    const int v = mesh.Face(f)[r];
    const int q = (((this->Orient.CornerBranch(f, r) - this->Orient.VertexBranch(v)) % n + n) % n) *
      (4 / n);
    if (!this->Stripes.FaceCoordinates(mesh, f, r, q, this->UV[f]))
    {
      this->Singular[f] = 1;
    }
  }
  this->CoordinateSeconds = Since(start);
  return true;
}

Vec3 OrientedTiling::FaceDirection(const SurfaceMesh& mesh, int f) const
{
  const int r = this->References[f];
  const int v = mesh.Face(f)[r];
  const int n = this->Orient.Symmetry();
  const double angle = this->Orient.OrientedAngle(v) +
    (this->Orient.CornerBranch(f, r) - this->Orient.VertexBranch(v)) * kTwoPi / n;
  return mesh.DirectionVector(v, angle);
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
