#include "rapPrincipalCurvatures.h"

#include <cmath>

namespace rap
{

namespace
{
using Vec2 = Eigen::Vector2d;
// A symmetric 2x2 tensor (e, f, g) = [[e, f], [f, g]] and a symmetric cubic
// form (a, b, c, d), both in some orthonormal tangent basis.
using Tensor2 = Eigen::Vector3d;
using Cubic2 = Eigen::Vector4d;

double Bilinear(const Tensor2& k, const Vec2& x, const Vec2& y)
{
  return k[0] * x[0] * y[0] + k[1] * (x[0] * y[1] + x[1] * y[0]) + k[2] * x[1] * y[1];
}

double Trilinear(const Cubic2& c, const Vec2& x, const Vec2& y, const Vec2& z)
{
  return c[0] * x[0] * y[0] * z[0] +
    c[1] * (x[0] * y[0] * z[1] + x[0] * y[1] * z[0] + x[1] * y[0] * z[0]) +
    c[2] * (x[0] * y[1] * z[1] + x[1] * y[0] * z[1] + x[1] * y[1] * z[0]) +
    c[3] * x[1] * y[1] * z[1];
}

// Re-express a tensor in the basis (p, q), given in the old basis' coordinates.
Tensor2 ChangeBasis(const Tensor2& k, const Vec2& p, const Vec2& q)
{
  return Tensor2(Bilinear(k, p, p), Bilinear(k, p, q), Bilinear(k, q, q));
}

Cubic2 ChangeBasis(const Cubic2& c, const Vec2& p, const Vec2& q)
{
  return Cubic2(
    Trilinear(c, p, p, p), Trilinear(c, p, p, q), Trilinear(c, p, q, q), Trilinear(c, q, q, q));
}

// The smallest rotation taking unit normal `from` to unit normal `to`, applied
// to x (Rodrigues with the unnormalised axis k = from x to, |k| = sin).
// Opposite normals (a fold) turn x around.
Vec3 RotateBetweenNormals(const Vec3& x, const Vec3& from, const Vec3& to)
{
  const double c = from.dot(to);
  if (c <= -1.0 + 1e-12)
  {
    return -x;
  }
  const Vec3 k = from.cross(to);
  return c * x + k.cross(x) + (k.dot(x) / (1.0 + c)) * k;
}

// Coordinates (alpha, beta) of basis vector u (tangent at normal n) once
// rotated into the plane of the orthonormal frame (t, b, m). The rotated
// second basis vector n x u then has coordinates (-beta, alpha).
Vec2 RotatedCoordinates(const Vec3& u, const Vec3& n, const Vec3& t, const Vec3& b, const Vec3& m)
{
  const Vec3 r = RotateBetweenNormals(u, n, m);
  return Vec2(r.dot(t), r.dot(b));
}

// x = A^-1 rhs for the symmetric tridiagonal A with diagonal d and
// off-diagonal o (A(k, k + 1) = A(k + 1, k) = o[k]), by Cholesky: the normal
// equations of both fits have this shape. These are the operations of
// Eigen::LLT on the non-zero entries of A, in the same order, so the result is
// Eigen's (up to the signs of zeros) at a fraction of its cost. Returns false
// when A is not positive definite.
template <int N>
bool SolveTridiagonal(const double (&d)[N], const double (&o)[N - 1], const double (&rhs)[N],
  double (&x)[N])
{
  double l[N];     // diagonal of L
  double m[N - 1]; // sub-diagonal of L
  for (int k = 0; k < N; ++k)
  {
    const double pivot = k > 0 ? d[k] - m[k - 1] * m[k - 1] : d[k];
    if (!(pivot > 0.0))
    {
      return false;
    }
    l[k] = std::sqrt(pivot);
    if (k + 1 < N)
    {
      m[k] = o[k] / l[k];
    }
  }
  double y[N]; // L y = rhs
  for (int k = 0; k < N; ++k)
  {
    y[k] = (k > 0 ? rhs[k] - y[k - 1] * m[k - 1] : rhs[k]) / l[k];
  }
  for (int k = N - 1; k >= 0; --k) // L^T x = y
  {
    x[k] = (k + 1 < N ? y[k] - m[k] * x[k + 1] : y[k]) / l[k];
  }
  return true;
}

int CornerOf(const Triangle& t, int v)
{
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}

// SurfaceMesh::VertexNormal, which a Topology build does not have: the
// angle-weighted unit normal, +z for a vertex without faces.
Vec3 AngleWeightedNormal(const SurfaceMesh& mesh, int v)
{
  if (mesh.GetBuildLevel() == SurfaceMesh::BuildLevel::Full)
  {
    return mesh.VertexNormal(v);
  }
  Vec3 n = Vec3::Zero();
  for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
  {
    const int f = mesh.SpokeFace(v, k);
    const Triangle& t = mesh.Face(f);
    const int c = CornerOf(t, v);
    const Vec3& p = mesh.Point(v);
    const Vec3 a = mesh.Point(t[(c + 1) % 3]) - p;
    const Vec3 b = mesh.Point(t[(c + 2) % 3]) - p;
    n += std::atan2(a.cross(b).norm(), a.dot(b)) * mesh.FaceNormal(f);
  }
  const double norm = n.norm();
  return norm > 0.0 ? Vec3(n / norm) : Vec3::UnitZ();
}

// Face frame: t along edge 0, m the face normal, b = m x t.
void FaceFrame(const SurfaceMesh& mesh, int f, Vec3& t, Vec3& b, Vec3& m)
{
  const Triangle& tri = mesh.Face(f);
  t = (mesh.Point(tri[1]) - mesh.Point(tri[0])).normalized();
  m = mesh.FaceNormal(f);
  b = m.cross(t);
}

// Meyer et al.'s mixed Voronoi areas of the three corners (trimesh2's formula):
// the Voronoi region for acute triangles, fixed fractions for obtuse ones.
Eigen::Vector3d CornerAreasOf(const Vec3& p0, const Vec3& p1, const Vec3& p2)
{
  const Vec3 e[3] = { p2 - p1, p0 - p2, p1 - p0 }; // e[k] is opposite corner k
  const double area = 0.5 * e[0].cross(e[1]).norm();
  const double l2[3] = { e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm() };
  const double w[3] = { l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
    l2[2] * (l2[0] + l2[1] - l2[2]) };
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k)
  {
    if (w[k] <= 0.0) // obtuse at corner k
    {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      c[k1] = -0.25 * l2[k2] * area / e[k].dot(e[k2]);
      c[k2] = -0.25 * l2[k1] * area / e[k].dot(e[k1]);
      c[k] = area - c[k1] - c[k2];
      return c;
    }
  }
  const double scale = 0.5 * area / (w[0] + w[1] + w[2]);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = scale * (w[(k + 1) % 3] + w[(k + 2) % 3]);
  }
  return c;
}
}

void CurvatureField::Resize(int n)
{
  this->MaxCurvature.assign(n, 0.0);
  this->MinCurvature.assign(n, 0.0);
  this->MaxDirection.assign(n, Vec3::Zero());
  this->MinDirection.assign(n, Vec3::Zero());
  this->MaxDerivative.assign(n, 0.0);
  this->MinDerivative.assign(n, 0.0);
}

void PrincipalCurvatures::Compute(const SurfaceMesh& mesh, const ParallelFor& parallelFor,
  const std::function<void(double)>& progress)
{
  // resize, not Resize: Diagonalise writes every entry, and the vectors of
  // Vec3 are then first touched in parallel.
  const int nv = mesh.NumberOfVertices();
  CurvatureField& r = this->Result;
  for (std::vector<double>* values :
    { &r.MaxCurvature, &r.MinCurvature, &r.MaxDerivative, &r.MinDerivative })
  {
    ResizeFresh(*values, nv);
  }
  ResizeFresh(r.MaxDirection, nv);
  ResizeFresh(r.MinDirection, nv);
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  this->Out.MaxCurvature = r.MaxCurvature.data();
  this->Out.MinCurvature = r.MinCurvature.data();
  this->Out.MaxDirection = r.MaxDirection.data()->data();
  this->Out.MinDirection = r.MinDirection.data()->data();
  this->Out.Tensor = nullptr;
  this->Out.MaxDerivative = r.MaxDerivative.data();
  this->Out.MinDerivative = r.MinDerivative.data();
  this->Run(mesh, parallelFor, progress);
}

void PrincipalCurvatures::Compute(const SurfaceMesh& mesh, const CurvatureOutput& output,
  const ParallelFor& parallelFor, const std::function<void(double)>& progress)
{
  this->Result = CurvatureField();
  this->Out = output;
  this->Run(mesh, parallelFor, progress);
}

void PrincipalCurvatures::Run(const SurfaceMesh& mesh, const ParallelFor& parallelFor,
  const std::function<void(double)>& progress)
{
  auto report = [&](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  this->ComputeNormalsAndAreas(mesh, parallelFor);
  this->FitFaceTensors(mesh, parallelFor);
  this->GatherVertexTensors(mesh, parallelFor);
  report(0.35);
  for (int i = 0; i < this->SmoothingIterations; ++i)
  {
    this->SmoothVertexTensors(mesh, parallelFor);
  }
  this->Diagonalise(parallelFor);
  report(0.5);
  if (this->ComputeDerivatives)
  {
    this->FitFaceDerivatives(mesh, parallelFor);
    this->GatherVertexDerivatives(mesh, parallelFor);
  }
  report(1.0);
}

void PrincipalCurvatures::ComputeNormalsAndAreas(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  ResizeFresh(this->CornerAreas, nf);
  parallelFor(nf, [&](int begin, int end) {
    for (int f = begin; f < end; ++f)
    {
      const Triangle& t = mesh.Face(f);
      this->CornerAreas[f] =
        CornerAreasOf(mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2])).cast<float>();
    }
  });
  ResizeFresh(this->Normals, nv);
  ResizeFresh(this->BasisU, nv);
  ResizeFresh(this->PointAreas, nv);
  parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      Vec3 n = Vec3::Zero();
      double area = 0.0;
      const Vec3& p = mesh.Point(v);
      for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
      {
        // Max's weights: the fan's spokes are counter-clockwise, so e1 x e2
        // points outwards; dividing by |e1|^2 |e2|^2 makes it exact on spheres.
        const Vec3 e1 = mesh.Point(mesh.Spoke(v, k)) - p;
        const Vec3 e2 = mesh.Point(mesh.Spoke(v, (k + 1) % mesh.NumberOfSpokes(v))) - p;
        n += e1.cross(e2) / (e1.squaredNorm() * e2.squaredNorm());
        const int f = mesh.SpokeFace(v, k);
        area += this->CornerAreas[f][CornerOf(mesh.Face(f), v)];
      }
      const double length = n.norm();
      n = length > 0.0 && std::isfinite(length) ? Vec3(n / length) : AngleWeightedNormal(mesh, v);
      this->Normals[v] = n;
      this->PointAreas[v] = area;
      Vec3 u = Vec3::UnitX();
      if (mesh.IsUsedVertex(v))
      {
        u = mesh.Point(mesh.Spoke(v, 0)) - p;
      }
      u -= u.dot(n) * n;
      if (!(u.norm() > 1e-300))
      {
        u = n.unitOrthogonal();
      }
      this->BasisU[v] = u.normalized();
    }
  });
}

void PrincipalCurvatures::FitFaceTensors(const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nf = mesh.NumberOfFaces();
  ResizeFresh(this->FaceFits, nf);
  ResizeFresh(this->FaceValid, nf);
  ResizeFresh(this->CornerRotations, 3 * static_cast<size_t>(nf));
  parallelFor(nf, [&](int begin, int end) {
    for (int f = begin; f < end; ++f)
    {
      const Triangle& tri = mesh.Face(f);
      Vec3 t, b, m;
      FaceFrame(mesh, f, t, b, m);
      for (int k = 0; k < 3; ++k)
      {
        const int v = tri[k];
        this->CornerRotations[3 * f + k] =
          RotatedCoordinates(this->BasisU[v], this->Normals[v], t, b, m);
      }
      // Least squares for II (e, f, g) from dn = II dp along the three edges:
      // rows [u v 0] -> dn.t and [0 u v] -> dn.b.
      Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
      {
        const int i = tri[k], j = tri[(k + 1) % 3];
        const Vec3 dp = mesh.Point(j) - mesh.Point(i);
        const Vec3 dn = this->Normals[j] - this->Normals[i];
        const double u = dp.dot(t), v = dp.dot(b);
        const double dnu = dn.dot(t), dnv = dn.dot(b);
        normal(0, 0) += u * u;
        normal(0, 1) += u * v;
        normal(1, 1) += u * u + v * v;
        normal(1, 2) += u * v;
        normal(2, 2) += v * v;
        rhs += Eigen::Vector3d(u * dnu, v * dnu + u * dnv, v * dnv);
      }
      const double d[3] = { normal(0, 0), normal(1, 1), normal(2, 2) };
      const double o[2] = { normal(0, 1), normal(1, 2) };
      const double r[3] = { rhs[0], rhs[1], rhs[2] };
      double x[3];
      const bool solved = SolveTridiagonal(d, o, r, x);
      const Tensor2 k(x[0], x[1], x[2]);
      const bool valid = solved && k.allFinite();
      this->FaceValid[f] = valid ? 1 : 0;
      this->FaceFits[f] << (valid ? k : Tensor2::Zero()), 0.0;
    }
  });
}

template <typename Form>
Form PrincipalCurvatures::SumOfFaceFits(const SurfaceMesh& mesh, int v, double& weight) const
{
  Form sum = Form::Zero();
  weight = 0.0;
  for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
  {
    const int f = mesh.SpokeFace(v, k);
    if (!this->FaceValid[f])
    {
      continue;
    }
    const int corner = CornerOf(mesh.Face(f), v);
    const Vec2& p = this->CornerRotations[3 * f + corner];
    const double w = this->CornerAreas[f][corner];
    const Form fit = this->FaceFits[f].template head<Form::RowsAtCompileTime>();
    sum += w * ChangeBasis(fit, p, Vec2(-p[1], p[0]));
    weight += w;
  }
  return sum;
}

void PrincipalCurvatures::GatherVertexTensors(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nv = mesh.NumberOfVertices();
  ResizeFresh(this->VertexTensors, nv);
  parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      double weight = 0.0;
      const Tensor2 sum = SumOfFaceFits<Tensor2>(mesh, v, weight);
      this->VertexTensors[v] = weight > 0.0 ? Tensor2(sum / weight) : Tensor2::Zero();
    }
  });
}

void PrincipalCurvatures::SmoothVertexTensors(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nv = mesh.NumberOfVertices();
  BigVector<Tensor2>& smoothed = this->SmoothedTensors;
  ResizeFresh(smoothed, nv);
  parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      // Area-weighted mean over v and its one-ring, each neighbour's tensor
      // rotated into v's tangent plane.
      double weight = this->PointAreas[v];
      Tensor2 sum = weight * this->VertexTensors[v];
      const Vec3& u = this->BasisU[v];
      const Vec3& n = this->Normals[v];
      for (int k = 0; k < mesh.NumberOfSpokes(v); ++k)
      {
        const int w = mesh.Spoke(v, k);
        const Vec3& nw = this->Normals[w];
        const Vec2 p = RotatedCoordinates(u, n, this->BasisU[w], nw.cross(this->BasisU[w]), nw);
        sum += this->PointAreas[w] * ChangeBasis(this->VertexTensors[w], p, Vec2(-p[1], p[0]));
        weight += this->PointAreas[w];
      }
      smoothed[v] = weight > 0.0 ? Tensor2(sum / weight) : this->VertexTensors[v];
    }
  });
  this->VertexTensors.swap(smoothed);
}

void PrincipalCurvatures::FitFaceDerivatives(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nf = mesh.NumberOfFaces();
  parallelFor(nf, [&](int begin, int end) {
    for (int f = begin; f < end; ++f)
    {
      if (!this->FaceValid[f])
      {
        this->FaceFits[f] = Cubic2::Zero();
        continue;
      }
      const Triangle& tri = mesh.Face(f);
      Vec3 t, b, m;
      FaceFrame(mesh, f, t, b, m);
      // The corners' tensors in the face frame: the face basis (t, b) has
      // coordinates (alpha, -beta) and (beta, alpha) in the rotated vertex basis.
      Tensor2 corner[3];
      for (int k = 0; k < 3; ++k)
      {
        const Vec2& p = this->CornerRotations[3 * f + k];
        corner[k] = ChangeBasis(this->VertexTensors[tri[k]], Vec2(p[0], -p[1]), Vec2(p[1], p[0]));
      }
      // Least squares for C (a, b, c, d) from dII = C dp along the edges:
      // rows [u v 0 0] -> de, [0 u v 0] -> df, [0 0 u v] -> dg.
      Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
      Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
      for (int k = 0; k < 3; ++k)
      {
        const int k1 = (k + 1) % 3;
        const Vec3 dp = mesh.Point(tri[k1]) - mesh.Point(tri[k]);
        const Tensor2 dk = corner[k1] - corner[k];
        const double u = dp.dot(t), v = dp.dot(b);
        normal(0, 0) += u * u;
        normal(0, 1) += u * v;
        normal(1, 1) += u * u + v * v;
        normal(1, 2) += u * v;
        normal(2, 2) += u * u + v * v;
        normal(2, 3) += u * v;
        normal(3, 3) += v * v;
        rhs += Eigen::Vector4d(u * dk[0], v * dk[0] + u * dk[1], v * dk[1] + u * dk[2], v * dk[2]);
      }
      const double d[4] = { normal(0, 0), normal(1, 1), normal(2, 2), normal(3, 3) };
      const double o[3] = { normal(0, 1), normal(1, 2), normal(2, 3) };
      const double r[4] = { rhs[0], rhs[1], rhs[2], rhs[3] };
      double x[4];
      const bool solved = SolveTridiagonal(d, o, r, x);
      const Cubic2 c(x[0], x[1], x[2], x[3]);
      this->FaceFits[f] = solved && c.allFinite() ? c : Cubic2::Zero();
    }
  });
}

void PrincipalCurvatures::Diagonalise(const ParallelFor& parallelFor)
{
  const int nv = static_cast<int>(this->VertexTensors.size());
  const CurvatureOutput& out = this->Out;
  parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      out.MaxDerivative[v] = 0.0;
      out.MinDerivative[v] = 0.0;
      Eigen::Map<Vec3> tmax(out.MaxDirection + 3 * v);
      Eigen::Map<Vec3> tmin(out.MinDirection + 3 * v);
      if (!(this->PointAreas[v] > 0.0))
      {
        // Unused vertex: zeros.
        out.MaxCurvature[v] = out.MinCurvature[v] = 0.0;
        tmax.setZero();
        tmin.setZero();
        if (out.Tensor)
        {
          Eigen::Map<Eigen::Matrix3d>(out.Tensor + 9 * v).setZero();
        }
        continue;
      }
      const Tensor2& k = this->VertexTensors[v];
      // The angle of the eigenvector of the larger eigenvalue.
      const double theta = 0.5 * std::atan2(2.0 * k[1], k[0] - k[2]);
      const Vec2 dmax(std::cos(theta), std::sin(theta));
      const Vec2 dmin(-dmax[1], dmax[0]);
      const Vec3& u = this->BasisU[v];
      const Vec3 w = this->Normals[v].cross(u);
      const double kmax = Bilinear(k, dmax, dmax);
      const double kmin = Bilinear(k, dmin, dmin);
      const Vec3 maxDirection = dmax[0] * u + dmax[1] * w;
      const Vec3 minDirection = dmin[0] * u + dmin[1] * w;
      out.MaxCurvature[v] = kmax;
      out.MinCurvature[v] = kmin;
      tmax = maxDirection;
      tmin = minDirection;
      if (out.Tensor)
      {
        // Symmetric, so Eigen's column-major storage is also row-major.
        Eigen::Map<Eigen::Matrix3d>(out.Tensor + 9 * v) =
          kmax * maxDirection * maxDirection.transpose() +
          kmin * minDirection * minDirection.transpose();
      }
    }
  });
}

void PrincipalCurvatures::GatherVertexDerivatives(
  const SurfaceMesh& mesh, const ParallelFor& parallelFor)
{
  const int nv = mesh.NumberOfVertices();
  const CurvatureOutput& out = this->Out;
  parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      double weight = 0.0;
      const Cubic2 sum = SumOfFaceFits<Cubic2>(mesh, v, weight);
      const Vec3& u = this->BasisU[v];
      const Vec3& n = this->Normals[v];
      if (!(weight > 0.0))
      {
        continue; // derivatives stay zero
      }
      // The cubic form along the principal directions, in the basis (U, n x U).
      const Cubic2 c = sum / weight;
      const Vec3 w = n.cross(u);
      const Eigen::Map<const Vec3> tmax(out.MaxDirection + 3 * v);
      const Vec2 dmax(tmax.dot(u), tmax.dot(w));
      const Vec2 dmin(-dmax[1], dmax[0]);
      out.MaxDerivative[v] = Trilinear(c, dmax, dmax, dmax);
      out.MinDerivative[v] = Trilinear(c, dmin, dmin, dmin);
    }
  });
}

Eigen::Matrix3d PrincipalCurvatures::Tensor(int v) const
{
  const CurvatureField& r = this->Result;
  return r.MaxCurvature[v] * r.MaxDirection[v] * r.MaxDirection[v].transpose() +
    r.MinCurvature[v] * r.MinDirection[v] * r.MinDirection[v].transpose();
}

} // namespace rap
