#include "rapFieldPropagation.h"

#include "rapMath.h"

#include "rapHugePages.h"
#include "rapMultilevelSolver.h"
#include "rapUnionFind.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

namespace rap
{

namespace
{
using Complex = std::complex<double>;
using Matrix = MultilevelSolver::Matrix;
using Vector = MultilevelSolver::Vector;

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/**
 * The connection Laplacian on the unknowns (index[v] >= 0, numbered 0..n-1)
 * plus extraDiagonal[v]. Row i, column j holds -w_ij exp(-i N rho_ij) (so
 * that z^H A z is the energy); entries towards known vertices move to the
 * right-hand side as -A_ij known[j] when rhs is given.
 */
Matrix Assemble(const FieldConnection& frames, int symmetry, const std::vector<int>& index, int n,
  const std::vector<double>& extraDiagonal, const std::vector<Complex>& known, Vector* rhs)
{
  const SurfaceMesh& mesh = frames.Mesh();
  const int nv = mesh.NumberOfVertices();
  std::vector<int> rowVertex(n);
  long long upper = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (index[v] >= 0)
    {
      rowVertex[index[v]] = v;
      upper += 1 + frames.SpokeBegin(v + 1) - frames.SpokeBegin(v);
    }
  }
  // Fresh entries (rap::ResizeFreshEntries, as the stripes' and the
  // hierarchy's matrices): Eigen's resizeNonZeros zero-fills the values in
  // 4 KiB page faults before any huge-page advice can act.
  Matrix a(n, n);
  ResizeFreshEntries(a, static_cast<std::ptrdiff_t>(upper));
  int* outer = a.outerIndexPtr();
  int* inner = a.innerIndexPtr();
  Complex* value = a.valuePtr();
  std::vector<std::pair<int, Complex>> row;
  int fill = 0;
  for (int r = 0; r < n; ++r)
  {
    const int v = rowVertex[r];
    outer[r] = fill;
    row.clear();
    double diagonal = extraDiagonal.empty() ? 0.0 : extraDiagonal[v];
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const int u = frames.Neighbour(s);
      const double w = frames.Weight(s);
      diagonal += w;
      const Complex entry = -w * std::polar(1.0, -symmetry * frames.Transport(s));
      if (index[u] >= 0)
      {
        row.emplace_back(index[u], entry);
      }
      else if (rhs)
      {
        (*rhs)[r] -= entry * known[u];
      }
    }
    row.emplace_back(r, Complex(diagonal));
    std::sort(row.begin(), row.end(),
      [](const std::pair<int, Complex>& x, const std::pair<int, Complex>& y) {
        return x.first < y.first;
      });
    for (size_t k = 0; k < row.size(); ++k)
    {
      if (fill > outer[r] && inner[fill - 1] == row[k].first)
      {
        value[fill - 1] += row[k].second; // a neighbour met twice (tiny meshes)
        continue;
      }
      inner[fill] = row[k].first;
      value[fill] = row[k].second;
      ++fill;
    }
  }
  outer[n] = fill;
  a.resizeNonZeros(fill);
  return a;
}

// Direct or multilevel solution of one Hermitian positive definite system.
class SystemSolver
{
public:
  bool Setup(Matrix&& k, bool multilevel, const FieldPropagation::Options& options,
    std::function<void(int, double)> monitor, std::string& error)
  {
    this->UseMultilevel = multilevel;
    if (multilevel)
    {
      this->Iterative.GetOptions().Tolerance = options.Tolerance;
      this->Iterative.GetOptions().MaximumIterations = options.MaximumIterations;
      this->Iterative.Monitor = std::move(monitor);
      return this->Iterative.Setup(std::move(k), error);
    }
    this->Direct.compute(Eigen::SparseMatrix<Complex>(k));
    // LDLT also factorises indefinite matrices; the iterative solver could
    // not, so both refuse them alike.
    if (this->Direct.info() != Eigen::Success || !(this->Direct.vectorD().real().minCoeff() > 0.0))
    {
      error = "the system is not positive definite (a part of the surface whose edges all "
              "have zero weight?)";
      return false;
    }
    return true;
  }
  bool Solve(const Vector& b, Vector& x, bool useGuess, std::string& error)
  {
    if (!this->UseMultilevel)
    {
      x = this->Direct.solve(b);
      return true;
    }
    return this->Iterative.Solve(
      b, x, useGuess ? MultilevelSolver::Start::Guess : MultilevelSolver::Start::Coarse, error);
  }
  bool UseMultilevel = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> Direct;
  MultilevelSolver Iterative;
};

// Per-vertex normal-cycle curvature tensor (Cohen-Steiner & Morvan 2003):
// sum over incident edges of (signed dihedral angle x half length) e e^T,
// over the vertex area. Its major eigenvector is the minimum-curvature
// direction; convex edges count positive with outward normals.
std::vector<Eigen::Matrix3d> NormalCycleTensors(const SurfaceMesh& mesh)
{
  std::vector<Eigen::Matrix3d> t(mesh.NumberOfVertices(), Eigen::Matrix3d::Zero());
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int twin = mesh.Twin(h);
    if (twin < 0)
    {
      continue;
    }
    const Vec3& n1 = mesh.FaceNormal(SurfaceMesh::FaceOf(h)); // the face with a -> b
    const Vec3& n2 = mesh.FaceNormal(SurfaceMesh::FaceOf(twin));
    const int a = mesh.From(h), b = mesh.To(h);
    const Vec3 edge = mesh.Point(b) - mesh.Point(a);
    const double length = edge.norm();
    const Vec3 unit = edge / length;
    const double beta = std::atan2(n1.cross(n2).dot(unit), n1.dot(n2));
    const Eigen::Matrix3d c = (0.5 * beta * length) * unit * unit.transpose();
    t[a] += c;
    t[b] += c;
  }
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (mesh.IsUsedVertex(v))
    {
      t[v] /= mesh.VertexArea(v);
    }
  }
  return t;
}

// A deterministic, intrinsic start for the smoothest field's eigensolver (it
// depends on vertex ids only), so that moving the mesh moves the field with
// it: phases from the fractional parts of multiples of irrational numbers,
// one per block column.
Eigen::MatrixXcd IntrinsicStart(const std::vector<int>& vertices, int blockSize)
{
  static const double kIrrational[] = { 0.6180339887498949,
    0.4142135623730950,
    0.7320508075688772,
    0.2360679774997897,
    0.6457513110645906,
    0.3166247903554 };
  const int n = static_cast<int>(vertices.size());
  Eigen::MatrixXcd block(n, blockSize);
  for (int j = 0; j < blockSize; ++j)
  {
    const double g = kIrrational[j % 6] + 0.1 * (j / 6);
    for (int k = 0; k < n; ++k)
    {
      const double t = std::fmod(g * vertices[k], 1.0);
      block(k, j) = std::polar(1.0, 2.0 * rap::Pi * t);
    }
  }
  return block;
}

// An eigenvector has no phase of its own, and a phase turns the whole field
// (by arg / N): take that of the start's M-projection onto it, the limit of
// inverse iteration from the same start (its first column), so that both
// solvers agree.
void AlignPhase(const Eigen::VectorXd& mass, const Eigen::MatrixXcd& start, Vector& x)
{
  const Complex projection = (mass.cast<Complex>().cwiseProduct(x)).dot(start.col(0));
  if (std::abs(projection) > 0.0)
  {
    x *= projection / std::abs(projection);
  }
}
}

FieldPropagation::FieldPropagation(const SurfaceMesh& mesh)
  : Mesh(mesh)
  , Frames(mesh)
{
}

void FieldPropagation::ClearInputs()
{
  this->CurveSamples.clear();
  this->Explicit.clear();
  this->DataVectors.clear();
  this->DataTensors.clear();
  this->DataMask.clear();
}

void FieldPropagation::AddCurveSample(int vertex, const Vec3& tangent)
{
  this->CurveSamples.emplace_back(vertex, tangent);
}

void FieldPropagation::SetConstraint(int vertex, Complex z)
{
  this->Explicit.emplace_back(vertex, z);
}

void FieldPropagation::SetDataVectors(std::vector<Vec3> vectors)
{
  this->DataVectors = std::move(vectors);
  this->DataTensors.clear();
}

void FieldPropagation::SetDataTensors(std::vector<Eigen::Matrix3d> tensors)
{
  this->DataTensors = std::move(tensors);
  this->DataVectors.clear();
}

void FieldPropagation::SetDataMask(std::vector<char> hard)
{
  this->DataMask = std::move(hard);
}

void FieldPropagation::Warn(const std::string& text)
{
  this->WarningText += (this->WarningText.empty() ? "" : "; ") + text;
}

void FieldPropagation::Report(double fraction) const
{
  if (this->Progress)
  {
    this->Progress(std::min(1.0, std::max(0.0, fraction)));
  }
}

bool FieldPropagation::CheckData(std::string& error) const
{
  const int nv = this->Mesh.NumberOfVertices();
  const int n = this->Settings.Symmetry;
  const bool vectors = !this->DataVectors.empty();
  const bool tensors = !this->DataTensors.empty();
  const size_t dataSize = vectors ? this->DataVectors.size() : this->DataTensors.size();
  if ((vectors || tensors) && dataSize != static_cast<size_t>(nv))
  {
    error = "the data field has " + std::to_string(dataSize) + " values for " + std::to_string(nv) +
      " points";
    return false;
  }
  if (tensors && n % 2 != 0)
  {
    error = "a tensor has no sign, so it cannot define a field of symmetry order " +
      std::to_string(n) + " (use 2 or 4, or give vectors)";
    return false;
  }
  if (!this->DataMask.empty() && !(vectors || tensors))
  {
    error = "a constraint mask was given without a data field";
    return false;
  }
  if (!this->DataMask.empty() && this->DataMask.size() != static_cast<size_t>(nv))
  {
    error = "the constraint mask has " + std::to_string(this->DataMask.size()) + " values for " +
      std::to_string(nv) + " points";
    return false;
  }
  return true;
}

bool FieldPropagation::CurveConstraints(std::vector<Complex>& hardValue, std::string& error)
{
  // The mean power form of the projected unit tangents.
  const SurfaceMesh& mesh = this->Mesh;
  const int nv = mesh.NumberOfVertices();
  const int n = this->Settings.Symmetry;
  std::vector<Complex> sum(nv, 0.0);
  std::vector<int> count(nv, 0);
  for (const auto& sample : this->CurveSamples)
  {
    const int v = sample.first;
    if (v < 0 || v >= nv || !mesh.IsUsedVertex(v))
    {
      error = "a curve sample refers to point " + std::to_string(v) +
        ", which is not a vertex of the surface";
      return false;
    }
    const Complex z = this->Frames.PowerFromVector(v, sample.second, n);
    if (std::abs(z) > 0.0 && this->Hard[v] == 0)
    {
      sum[v] += z / std::abs(z);
      ++count[v];
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (count[v] > 0)
    {
      this->Hard[v] = 1;
      hardValue[v] = sum[v] / static_cast<double>(count[v]);
    }
  }
  return true;
}

bool FieldPropagation::CollectConstraints(std::vector<Complex>& hardValue,
  std::vector<Complex>& guide, std::vector<double>& guideWeight, std::string& error)
{
  const SurfaceMesh& mesh = this->Mesh;
  const int nv = mesh.NumberOfVertices();
  const int n = this->Settings.Symmetry;
  const bool vectors = !this->DataVectors.empty();
  const bool tensors = !this->DataTensors.empty();
  if (!this->CheckData(error))
  {
    return false;
  }
  for (const auto& c : this->Explicit)
  {
    if (c.first < 0 || c.first >= nv || !mesh.IsUsedVertex(c.first))
    {
      error = "a constraint refers to point " + std::to_string(c.first) +
        ", which is not a vertex of the surface";
      return false;
    }
    this->Hard[c.first] = 1;
    hardValue[c.first] = c.second;
  }
  if (!this->CurveConstraints(hardValue, error))
  {
    return false;
  }

  if (vectors || tensors)
  {
    const double h = mesh.MeanEdgeLength();
    const double weight = this->Settings.SmoothingWeight;
    for (int v = 0; v < nv; ++v)
    {
      if (!mesh.IsUsedVertex(v) || this->Hard[v])
      {
        continue;
      }
      const Complex q = vectors ? this->Frames.PowerFromVector(v, this->DataVectors[v], n)
                                : this->Frames.PowerFromTensor(v, this->DataTensors[v], n);
      const bool masked = !this->DataMask.empty() && this->DataMask[v];
      if (masked || (this->Settings.SoftGuidance && !(weight > 0.0)))
      {
        this->Hard[v] = 1;
        hardValue[v] = q;
      }
      else if (this->Settings.SoftGuidance)
      {
        guide[v] = q;
        guideWeight[v] = mesh.VertexArea(v) / (weight * h * h);
      }
    }
  }
  return true;
}

bool FieldPropagation::CurvatureGuidance(const std::vector<int>& vertices,
  const std::vector<Eigen::Matrix3d>& curvature, std::vector<Complex>& guide,
  std::vector<double>& guideWeight)
{
  const int n = this->Settings.Symmetry;
  const double h = this->Mesh.MeanEdgeLength();
  double largest = 0.0;
  std::vector<Complex> q(vertices.size());
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    // Negated so that the major direction is the maximum-curvature one.
    q[k] = this->Frames.PowerFromTensor(vertices[k], -curvature[vertices[k]], n);
    largest = std::max(largest, std::abs(q[k]));
  }
  if (!(largest * h > 1e-8))
  {
    return false; // no anisotropy
  }
  const double weight = this->Settings.SmoothingWeight;
  for (size_t k = 0; k < vertices.size(); ++k)
  {
    const int v = vertices[k];
    if (weight > 0.0)
    {
      guide[v] = q[k];
      guideWeight[v] = this->Mesh.VertexArea(v) / (weight * h * h);
    }
    else
    {
      this->Hard[v] = 1;
      this->Z[v] = q[k];
    }
  }
  return true;
}

int FieldPropagation::ClassifyComponents(std::vector<Complex>& guide,
  std::vector<double>& guideWeight, std::vector<int>& component, std::vector<char>& determined,
  std::vector<std::vector<int>>& loose)
{
  const SurfaceMesh& mesh = this->Mesh;
  const int nv = mesh.NumberOfVertices();
  std::vector<int> faceComponent;
  const int components = mesh.FaceComponents(faceComponent);
  component.assign(nv, -1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int v : mesh.Face(f))
    {
      component[v] = faceComponent[f];
    }
  }
  determined.assign(components, 0);
  std::vector<char> zeroConstraints(components, 0);
  for (int v = 0; v < nv; ++v)
  {
    if (component[v] < 0)
    {
      continue;
    }
    if ((this->Hard[v] && std::abs(this->Z[v]) > 0.0) ||
      (guideWeight[v] > 0.0 && std::abs(guide[v]) > 0.0))
    {
      determined[component[v]] = 1;
    }
    else if (this->Hard[v] || guideWeight[v] > 0.0)
    {
      zeroConstraints[component[v]] = 1;
    }
  }
  loose.assign(components, {});
  for (int v = 0; v < nv; ++v)
  {
    if (component[v] >= 0 && !determined[component[v]])
    {
      // Zero data says nothing about a direction: such a component counts as
      // unconstrained rather than giving a silent zero field.
      loose[component[v]].push_back(v);
      this->Hard[v] = 0;
      guideWeight[v] = 0.0;
      guide[v] = 0.0;
    }
  }
  int undetermined = 0;
  for (int c = 0; c < components; ++c)
  {
    undetermined += determined[c] ? 0 : 1;
    if (!determined[c] && zeroConstraints[c])
    {
      this->Warn("a surface component has only zero-magnitude constraints and counts as "
                 "unconstrained");
    }
  }
  return undetermined;
}

bool FieldPropagation::CheckFallback(int undetermined, int components, std::string& error) const
{
  const int n = this->Settings.Symmetry;
  if (undetermined > 0 && this->Settings.Unconstrained == Fallback::None)
  {
    if (undetermined == components)
    {
      error = "there is nothing to propagate: no constraint curves, no data array and no "
              "fallback (choose the smoothest field or principal curvature alignment)";
    }
    else
    {
      error = std::to_string(undetermined) + " of the surface's " + std::to_string(components) +
        " connected components have no constraint and the fallback is None";
    }
    return false;
  }
  const bool curvature = undetermined > 0 && this->Settings.Unconstrained == Fallback::Curvature;
  if (curvature && n % 2 != 0)
  {
    error = "principal curvature directions have no sign, so they cannot guide a field of "
            "symmetry order " +
      std::to_string(n) + " (use the smoothest fallback, or N = 2 or 4)";
    return false;
  }
  return true;
}

std::vector<std::vector<int>> FieldPropagation::ApplyFallback(bool curvature,
  const std::vector<std::vector<int>>& loose, std::vector<char>& determined,
  std::vector<Complex>& guide, std::vector<double>& guideWeight)
{
  const std::vector<Eigen::Matrix3d> tensors =
    curvature ? NormalCycleTensors(this->Mesh) : std::vector<Eigen::Matrix3d>();
  std::vector<std::vector<int>> smoothest;
  for (size_t c = 0; c < determined.size(); ++c)
  {
    if (determined[c])
    {
      continue;
    }
    ++this->Stats.FallbackComponents;
    if (curvature && this->CurvatureGuidance(loose[c], tensors, guide, guideWeight))
    {
      determined[c] = 1;
      continue;
    }
    if (curvature)
    {
      this->Warn("a surface component has no curvature anisotropy (it is flat or "
                 "umbilic); it got the smoothest field instead");
    }
    smoothest.push_back(loose[c]);
  }
  return smoothest;
}

bool FieldPropagation::Solve(std::string& error)
{
  const SurfaceMesh& mesh = this->Mesh;
  const int nv = mesh.NumberOfVertices();
  this->Stats = Statistics();
  this->Stats.IntrinsicFlips = this->Frames.NumberOfIntrinsicFlips();
  this->WarningText.clear();
  this->Z.assign(nv, 0.0);
  this->Hard.assign(nv, 0);
  const int n = this->Settings.Symmetry;
  if (n < 1)
  {
    error = "the symmetry order must be at least 1";
    return false;
  }
  if (!(this->Settings.SmoothingWeight >= 0.0))
  {
    error = "the smoothing weight must be zero or positive";
    return false;
  }
  std::vector<Complex> guide(nv, 0.0);
  std::vector<double> guideWeight(nv, 0.0);
  if (!this->CollectConstraints(this->Z, guide, guideWeight, error))
  {
    return false;
  }
  this->Report(0.05);

  // Which components does some constraint or guidance determine?
  std::vector<int> component;
  std::vector<char> determined;
  std::vector<std::vector<int>> loose;
  const int undetermined =
    this->ClassifyComponents(guide, guideWeight, component, determined, loose);
  const int components = static_cast<int>(determined.size());
  if (!this->CheckFallback(undetermined, components, error))
  {
    return false;
  }
  const bool curvature = undetermined > 0 && this->Settings.Unconstrained == Fallback::Curvature;
  const std::vector<std::vector<int>> smoothest =
    this->ApplyFallback(curvature, loose, determined, guide, guideWeight);
  for (int v = 0; v < nv; ++v)
  {
    this->Stats.ConstrainedVertices += this->Hard[v] ? 1 : 0;
  }

  std::vector<char> unknown(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    unknown[v] = component[v] >= 0 && determined[component[v]] && !this->Hard[v];
  }
  if (!this->SolveLinear(unknown, guide, guideWeight, error))
  {
    return false;
  }
  if (this->Settings.ResolveZeroLines && n % 2 == 0 && this->DataVectors.empty() &&
    this->DataTensors.empty())
  {
    this->Stats.ZeroLineVertices = this->ResolveZeroLines(unknown);
  }
  for (const std::vector<int>& vertices : smoothest)
  {
    if (!this->SolveSmoothest(vertices, error))
    {
      return false;
    }
  }
  this->Report(1.0);
  return true;
}

namespace
{
// See FieldPropagation::ResolveZeroLines.
constexpr double ZeroLineBandMagnitude = 0.9;
}

int FieldPropagation::ResolveZeroLines(const std::vector<char>& unknown)
{
  const SurfaceMesh& mesh = this->Mesh;
  const FieldConnection& frames = this->Frames;
  const int nv = mesh.NumberOfVertices();
  const int n = this->Settings.Symmetry;
  const double tiny = 1e-12;
  // The magnitude of a decided field (the largest: the constraints'), and
  // the share of it below which the band around a line lies.
  std::vector<double> magnitude(nv);
  double decided = 0.0;
  for (int v = 0; v < nv; ++v)
  {
    magnitude[v] = std::abs(this->Z[v]);
    decided = std::max(decided, magnitude[v]);
  }
  const double undecided = ZeroLineBandMagnitude * decided;
  auto transported = [&](int spoke, Complex z) {
    return std::polar(1.0, n * frames.Transport(spoke)) * z;
  };
  // Jump spokes: neighbours more than 120 degrees apart in power form, or
  // an unknown at zero (a line through vertices) and its neighbours, at
  // least one of them an unknown; joined into lines through their ends (the
  // line crosses a triangle through two of its edges, which share a vertex).
  UnionFind lines(nv);
  std::vector<char> onJump(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    const double rv = magnitude[v];
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const int w = frames.Neighbour(s);
      const double rw = magnitude[w];
      // Between two decided vertices there is no zero line (nor a band).
      if (w <= v || (!unknown[v] && !unknown[w]) || (rv >= undecided && rw >= undecided))
      {
        continue;
      }
      if ((rv < tiny && unknown[v]) || (rw < tiny && unknown[w]) ||
        std::real(std::conj(this->Z[w]) * transported(s, this->Z[v])) < -0.5 * rv * rw)
      {
        lines.Join(v, w);
        onJump[v] = onJump[w] = 1;
      }
    }
  }
  // Lines with enough jumps (counted at their ends), and their extent.
  std::vector<int> line(nv, -1);
  std::vector<int> ends(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    ends[lines.Find(v)] += onJump[v];
  }
  std::vector<Eigen::AlignedBox3d> extent;
  std::vector<int> root(nv, -1);
  for (int v = 0; v < nv; ++v)
  {
    const int r = lines.Find(v);
    if (!onJump[v] || ends[r] < this->Settings.ZeroLineMinimumEdges)
    {
      continue;
    }
    if (root[r] < 0)
    {
      root[r] = static_cast<int>(extent.size());
      extent.emplace_back();
    }
    line[v] = root[r];
    extent[line[v]].extend(mesh.Point(v));
  }
  const int count = static_cast<int>(extent.size());
  if (count == 0)
  {
    return 0;
  }
  std::vector<double> reach(count);
  for (int l = 0; l < count; ++l)
  {
    reach[l] = 0.5 * extent[l].diagonal().norm();
  }
  // The band of each line: the vertices nearer to it than to any other line,
  // within its reach and undecided (multi-source Dijkstra along the
  // operator's edges, through the unknowns whose magnitude is below
  // ZeroLineBandMagnitude of the constraints': the band does not leak over a
  // rim where the field is decided, around the cone points of a box's
  // corners).
  std::vector<double> distance(nv, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v = 0; v < nv; ++v)
  {
    if (line[v] >= 0)
    {
      distance[v] = 0.0;
      queue.emplace(0.0, v);
    }
  }
  while (!queue.empty())
  {
    const Item item = queue.top();
    queue.pop();
    const int v = item.second;
    // The band stops at constraints: what lies beyond a curve is another face.
    if (item.first > distance[v] || !unknown[v])
    {
      continue;
    }
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const int w = frames.Neighbour(s);
      const double d = item.first + (mesh.Point(w) - mesh.Point(v)).norm();
      if (d < distance[w] && d < reach[line[v]] && magnitude[w] < undecided)
      {
        distance[w] = d;
        line[w] = line[v];
        queue.emplace(d, w);
      }
    }
  }
  // The axis followed through the real-like unknowns of each band (z within
  // 30 degrees of +-ref after transport), from each of its line's vertices
  // not reached yet: one piece per face a line crosses, as the axis is not
  // followed through constraints (that would lead it around the singular
  // corners where lines meet the curves, or the cone points of a box).
  std::vector<Complex> ref(nv, 0.0);
  std::vector<int> piece(nv, -1);
  std::vector<int> order;
  int pieces = 0;
  for (int v0 = 0; v0 < nv; ++v0)
  {
    if (line[v0] < 0 || piece[v0] >= 0 || distance[v0] > 0.0 || !unknown[v0] ||
      magnitude[v0] < tiny)
    {
      continue;
    }
    const int l = line[v0];
    const int p = pieces++;
    ref[v0] = this->Z[v0] / magnitude[v0];
    piece[v0] = p;
    const std::size_t first = order.size();
    order.push_back(v0);
    for (std::size_t k = first; k < order.size(); ++k)
    {
      const int v = order[k];
      for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
      {
        const int w = frames.Neighbour(s);
        if (line[w] != l || !unknown[w] || piece[w] >= 0)
        {
          continue;
        }
        const double r = magnitude[w];
        // At a zero the axis continues the neighbour's.
        const Complex u = r < tiny ? transported(s, ref[v]) : this->Z[w] / r;
        const Complex relative = std::conj(u) * transported(s, ref[v]);
        if (std::abs(std::imag(relative)) < 0.5)
        {
          ref[w] = std::real(relative) > 0.0 ? u : -u;
          piece[w] = p;
          order.push_back(w);
        }
      }
    }
  }
  // The lift: z + i t (m^2 - |z|^2) / m ref, m the band's edge value, so that
  // it is continuous where the band ends (|z| = m), and at the end of the
  // line's reach through the taper t.
  std::vector<Complex> lifted(this->Z.begin(), this->Z.end());
  for (const int v : order)
  {
    const double r = magnitude[v];
    const double taper = 0.5 * (1.0 + std::cos(Pi * distance[v] / reach[line[v]]));
    const double lift = taper * std::max(0.0, undecided * undecided - r * r) / undecided;
    lifted[v] += Complex(0.0, lift) * ref[v];
  }
  // Do no harm: a vertex keeps its lift only where no edge at it jumps (turns
  // by more than 120 degrees in power form, 60 for lines) clearly more than
  // it did before; the others are peeled off one by one (each peel checks
  // its neighbours again). That undoes what the lift would break: where a
  // piece's axis turned around a loop (a line that ends inside the surface)
  // its two signs meet, and beside a corner where the field turns quickly
  // a lifted vertex would jump against its decided neighbour. What is
  // peeled keeps its jump, as before.
  std::vector<char> isLifted(nv, 0);
  for (const int v : order)
  {
    isLifted[v] = lifted[v] != this->Z[v];
  }
  auto value = [&](int v) { return isLifted[v] ? lifted[v] : this->Z[v]; };
  auto cosine = [&](int s, Complex a, Complex b) {
    const double ra = std::abs(a), rb = std::abs(b);
    return ra < tiny || rb < tiny ? -1.0 : std::real(std::conj(b) * transported(s, a)) / (ra * rb);
  };
  std::vector<int> check(order.begin(), order.end());
  while (!check.empty())
  {
    const int v = check.back();
    check.pop_back();
    if (!isLifted[v])
    {
      continue;
    }
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const int w = frames.Neighbour(s);
      const double now = cosine(s, value(v), value(w));
      if (now < -0.5 && now < cosine(s, this->Z[v], this->Z[w]) - 0.05)
      {
        isLifted[v] = 0;
        for (int t = frames.SpokeBegin(v); t < frames.SpokeBegin(v + 1); ++t)
        {
          if (isLifted[frames.Neighbour(t)])
          {
            check.push_back(frames.Neighbour(t));
          }
        }
        break;
      }
    }
  }
  int changed = 0;
  std::vector<char> resolved(pieces, 0);
  for (const int v : order)
  {
    if (isLifted[v])
    {
      this->Z[v] = lifted[v];
      resolved[piece[v]] = 1;
      ++changed;
    }
  }
  this->Stats.ZeroLines = static_cast<int>(std::count(resolved.begin(), resolved.end(), 1));
  return changed;
}

bool FieldPropagation::SolveLinear(const std::vector<char>& unknown,
  const std::vector<Complex>& guide, const std::vector<double>& guideWeight, std::string& error)
{
  const int nv = this->Mesh.NumberOfVertices();
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v])
    {
      index[v] = n++;
    }
  }
  this->Stats.Unknowns += n;
  if (n == 0)
  {
    return true;
  }
  auto start = std::chrono::steady_clock::now();
  Vector b = Vector::Zero(n);
  for (int v = 0; v < nv; ++v)
  {
    if (index[v] >= 0)
    {
      b[index[v]] = guideWeight[v] * guide[v];
    }
  }
  Matrix k = Assemble(this->Frames, this->Settings.Symmetry, index, n, guideWeight, this->Z, &b);
  this->Stats.AssemblySeconds += Seconds(start);
  this->Report(0.15);

  const bool multilevel = this->Settings.UseMultilevel(n);
  start = std::chrono::steady_clock::now();
  SystemSolver solver;
  const double tolerance = this->Settings.Tolerance;
  auto monitor = [this, tolerance](int, double residual) {
    // Residuals fall roughly geometrically: report the fraction of the way
    // (in log scale) to the tolerance.
    this->Report(0.3 + 0.65 * std::log(residual) / std::log(tolerance));
  };
  if (!solver.Setup(std::move(k), multilevel, this->Settings, monitor, error))
  {
    return false;
  }
  this->Stats.SetupSeconds += Seconds(start);
  this->Report(0.3);
  start = std::chrono::steady_clock::now();
  Vector x;
  if (!solver.Solve(b, x, false, error))
  {
    return false;
  }
  this->Stats.SolveSeconds += Seconds(start);
  this->Stats.UsedMultilevel = multilevel;
  if (multilevel)
  {
    this->Stats.Levels = solver.Iterative.NumberOfLevels();
    this->Stats.Iterations += solver.Iterative.Iterations();
    this->Stats.RelativeResidual = solver.Iterative.RelativeResidual();
    if (!solver.Iterative.Converged())
    {
      this->Warn("the iterative solver stopped after " +
        std::to_string(solver.Iterative.Iterations()) + " iterations at relative residual " +
        std::to_string(solver.Iterative.RelativeResidual()));
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (index[v] >= 0)
    {
      this->Z[v] = x[index[v]];
    }
  }
  return true;
}

struct FieldPropagation::SmoothestProblem
{
  Matrix A;
  Matrix Shifted;
  Eigen::VectorXd Mass;
  double Shift = 0.0;
};

FieldPropagation::SmoothestProblem FieldPropagation::AssembleSmoothest(
  const std::vector<int>& vertices)
{
  const auto start = std::chrono::steady_clock::now();
  const SurfaceMesh& mesh = this->Mesh;
  const int nv = mesh.NumberOfVertices();
  const int n = static_cast<int>(vertices.size());
  std::vector<int> index(nv, -1);
  SmoothestProblem problem;
  problem.Mass.resize(n);
  for (int k = 0; k < n; ++k)
  {
    index[vertices[k]] = k;
    problem.Mass[k] = mesh.VertexArea(vertices[k]);
  }
  problem.A = Assemble(this->Frames, this->Settings.Symmetry, index, n, {}, this->Z, nullptr);
  double diagonal = 0.0;
  for (int k = 0; k < n; ++k)
  {
    diagonal += problem.A.coeff(k, k).real();
  }
  problem.Shift = 1e-6 * diagonal / problem.Mass.sum();
  problem.Shifted = problem.A;
  for (int k = 0; k < n; ++k)
  {
    problem.Shifted.coeffRef(k, k) += problem.Shift * problem.Mass[k];
  }
  this->Stats.AssemblySeconds += Seconds(start);
  this->Stats.Unknowns += n;
  return problem;
}

bool FieldPropagation::SolveSmoothest(const std::vector<int>& vertices, std::string& error)
{
  // Smallest eigenvector of A z = mu M z by block LOBPCG (rap::SmallestEigenvector),
  // preconditioned by the factorisation or a V-cycle of A + eps M. eps, tiny
  // next to the largest eigenvalues (about diag(A) / M), only makes the
  // matrix definite where A has a kernel (a flat disk: uniform fields).
  const int n = static_cast<int>(vertices.size());
  SmoothestProblem problem = this->AssembleSmoothest(vertices);
  const Matrix& a = problem.A;
  const Eigen::VectorXd& mass = problem.Mass;

  auto start = std::chrono::steady_clock::now();
  const bool multilevel = this->Settings.UseMultilevel(n);
  SystemSolver solver;
  if (!solver.Setup(std::move(problem.Shifted), multilevel, this->Settings, nullptr, error))
  {
    return false;
  }
  this->Stats.SetupSeconds += Seconds(start);
  this->Stats.UsedMultilevel = this->Stats.UsedMultilevel || multilevel;
  if (multilevel)
  {
    this->Stats.Levels = std::max(this->Stats.Levels, solver.Iterative.NumberOfLevels());
  }
  start = std::chrono::steady_clock::now();

  EigenOptions eigen;
  const int blockSize = std::max(1, std::min(this->Settings.SmoothestBlockSize, n));
  eigen.Shift = problem.Shift;
  eigen.Tolerance = 1e-6;
  eigen.MaximumIterations = 200;
  const double tolerance = eigen.Tolerance;
  eigen.Monitor = [this, tolerance](int, double residual) {
    this->Report(0.3 + 0.65 * std::log(std::max(residual, tolerance)) / std::log(tolerance));
  };
  const Eigen::MatrixXcd block = IntrinsicStart(vertices, blockSize);
  auto precondition = [&solver, multilevel](const Vector& r, Vector& z) {
    if (multilevel)
    {
      solver.Iterative.Precondition(r, z);
    }
    else
    {
      z = solver.Direct.solve(r);
    }
  };
  Vector x;
  EigenResult result;
  // With a hierarchy, start from the coarsest level's eigenvectors.
  const Eigen::MatrixXcd coarse =
    multilevel ? solver.Iterative.CoarseEigenvectors(mass, blockSize) : Eigen::MatrixXcd();
  if (!SmallestEigenvector(a,
        mass,
        precondition,
        coarse.cols() == blockSize ? coarse : block,
        eigen,
        x,
        result,
        error))
  {
    return false;
  }
  AlignPhase(mass, block, x);
  this->Stats.Iterations += result.Iterations;
  if (!result.Converged)
  {
    this->Warn("the smoothest field did not converge in " +
               std::to_string(eigen.MaximumIterations) + " iterations (residual " +
               std::to_string(result.Residual) + ")");
  }
  const double rms = std::sqrt(mass.sum());
  for (int k = 0; k < n; ++k)
  {
    this->Z[vertices[k]] = rms * x[k];
  }
  this->Stats.SolveSeconds += Seconds(start);
  return true;
}

Vec3 FieldPropagation::Direction(int v) const
{
  if (!this->Mesh.IsUsedVertex(v))
  {
    return Vec3::Zero();
  }
  return this->Frames.DirectionFromPower(v, this->Z[v], this->Settings.Symmetry);
}

Eigen::Matrix3d FieldPropagation::Tensor(int v) const
{
  if (!this->Mesh.IsUsedVertex(v))
  {
    return Eigen::Matrix3d::Zero();
  }
  const Vec3 u = this->Frames.DirectionFromPower(v, this->Z[v], 2);
  const Vec3 w = this->Mesh.VertexNormal(v).cross(u);
  return std::abs(this->Z[v]) * (u * u.transpose() - w * w.transpose());
}

void FieldPropagation::Decode(int v, Vec3& direction, Eigen::Matrix3d& tensor) const
{
  direction = this->Direction(v);
  if (this->Settings.Symmetry != 2 || !this->Mesh.IsUsedVertex(v))
  {
    tensor = this->Tensor(v);
    return;
  }
  const Vec3 w = this->Mesh.VertexNormal(v).cross(direction);
  tensor = std::abs(this->Z[v]) * (direction * direction.transpose() - w * w.transpose());
}

int FieldPropagation::FaceIndex(int f) const
{
  return this->Frames.FaceIndex(f, this->Z, this->Settings.Symmetry);
}

} // namespace rap
