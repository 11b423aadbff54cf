#include "rapStripeParameterization.h"

#include "rapMath.h"

#include "rapHugePages.h"
#include "rapMultilevelSolver.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace rap
{

namespace
{
// DirectionContinues: the cosine of the largest turn along one edge.
constexpr double kContinuesCosine = 0.5; // cos 60 degrees

// Columns in increasing order within each row of a compressed-row matrix
// (insertion sort: a handful of entries each), as rap::MultilevelSolver's
// sweeps expect.
void SortRowsByColumn(MultilevelSolver::Matrix& matrix)
{
  const int n = static_cast<int>(matrix.rows());
  const int* outer = matrix.outerIndexPtr();
  int* inner = matrix.innerIndexPtr();
  std::complex<double>* value = matrix.valuePtr();
  for (int i = 0; i < n; ++i)
  {
    for (int q = outer[i] + 1; q < outer[i + 1]; ++q)
    {
      const int column = inner[q];
      const std::complex<double> v = value[q];
      int t = q;
      for (; t > outer[i] && inner[t - 1] > column; --t)
      {
        inner[t] = inner[t - 1];
        value[t] = value[t - 1];
      }
      inner[t] = column;
      value[t] = v;
    }
  }
}
}

// One coupling of the energy: node B's phase should be R(node A's phase), with
// R = rotation by Omega, followed by conjugation if Conjugate.
struct StripeParameterization::Link
{
  int A, B;
  double Weight, Omega;
  bool Conjugate;
};

// The couplings of all problems, made once by Compute, and what the solve of
// each problem (connected set of sheets) reads from them.
struct StripeParameterization::Couplings
{
  const SurfaceMesh& Mesh;
  const Options& Settings;
  // Per node, the start of inverse iteration: kept in Psi (the same
  // numbering), which each problem's solve then overwrites with its result
  // (no node is in two problems), so that it takes no vector of its own.
  BigVector<Complex>& Start;
  BigVector<double> Weight;          // per edge
  BigVector<int> EdgeStart;          // per vertex, into VertexEdges
  BigVector<int> VertexEdges;        // the edges at each vertex
  BigVector<int> NodeProblem;        // per node, its problem (-1: unused vertex)
  BigVector<int> Local;              // per node, its index in its problem
  BigVector<char> Label;             // per node, conjugated unknown
  std::vector<BigVector<int>> Nodes; // per problem, its nodes
  std::vector<char> Doubled;         // per problem, solved as the double cover
  BigVector<int> ProblemLinks;       // link indices, problem by problem
  BigVector<int> LinkStart;          // per problem, into ProblemLinks
};

std::complex<double> StripeParameterization::Phase(int v, int q) const
{
  q &= 3;
  const std::complex<double>& p = this->Psi[2 * v + (q & 1)];
  return q >= 2 ? std::conj(p) : p;
}

Vec3 TurnIntoPlane(const Vec3& b, const Vec3& from, const Vec3& to)
{
  // Rodrigues about from x to, by the angle between the normals.
  const Vec3 axis = from.cross(to);
  const double c = from.dot(to);
  const double s2 = axis.squaredNorm();
  return s2 > 1e-24 ? Vec3(b * c + axis.cross(b) + axis * (axis.dot(b) * (1.0 - c) / s2)) : b;
}

bool DirectionContinues(const SurfaceMesh& mesh, int i, const Vec3& a, int j, const Vec3& b)
{
  // b turned from j's tangent plane into i's, so that a crease between i and
  // j does not count as a turn of the field.
  const Vec3 bi = TurnIntoPlane(b, mesh.VertexNormal(j), mesh.VertexNormal(i));
  return a.dot(bi) >= kContinuesCosine * a.norm() * b.norm() && a.squaredNorm() > 0.0 &&
         b.squaredNorm() > 0.0;
}

Vec3 StripeParameterization::Direction(int v, int q) const
{
  q &= 3;
  const Vec3& d = (q & 1) ? this->Y[v] : this->X[v];
  return q >= 2 ? Vec3(-d) : d;
}

double StripeParameterization::Increment(const SurfaceMesh& mesh, int i, int qi, int j, int qj) const
{
  const Vec3 e = mesh.Point(j) - mesh.Point(i);
  const double omega =
    0.5 * this->Frequency * (this->Direction(i, qi).dot(e) + this->Direction(j, qj).dot(e));
  // The phase difference closest to omega.
  return omega -
    std::arg(std::polar(1.0, omega) * this->Phase(i, qi) * std::conj(this->Phase(j, qj)));
}

int StripeParameterization::Turn(int f, int from, int to) const
{
  return to == (from + 1) % 3 ? this->Turns[3 * f + from] : (4 - this->Turns[3 * f + to]) & 3;
}

StripeParameterization::Link StripeParameterization::MakeLink(
  const SurfaceMesh& mesh, const BigVector<double>& weight, int k) const
{
  const int e = k / 2, s = k & 1;
  const int h = mesh.EdgeHalfEdgeOf(e);
  const int i = mesh.From(h), j = mesh.To(h);
  const Vec3 e3 = mesh.Point(j) - mesh.Point(i);
  const int q = (s + this->Turns[h]) & 3;
  const Vec3& di = s ? this->Y[i] : this->X[i];
  const Vec3 dj = ((q & 1) ? this->Y[j] : this->X[j]) * (q >= 2 ? -1.0 : 1.0);
  const double omega = 0.5 * this->Frequency * (di.dot(e3) + dj.dot(e3));
  return Link{ 2 * i + s, 2 * j + (q & 1), weight[e], omega, q >= 2 };
}

bool StripeParameterization::Compute(const SurfaceMesh& mesh,
  std::vector<Vec3> directions,
  std::vector<int> quarterTurns,
  std::vector<char> skipFaces,
  const Options& options,
  std::string& error,
  const ParallelFor& parallelFor)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  this->Problems = 0;
  this->OneAfterAnother = false;
  this->MultilevelProblems = 0;
  this->DoubledProblems = 0;
  this->SolverIterations = 0;
  if (static_cast<int>(directions.size()) != nv ||
    static_cast<int>(quarterTurns.size()) != 3 * nf ||
    (!skipFaces.empty() && static_cast<int>(skipFaces.size()) != nf))
  {
    error = "stripe parameterisation: directions, turns or skipped faces have the wrong size";
    return false;
  }
  if (!(options.Spacing > 0.0) || !std::isfinite(options.Spacing))
  {
    error = "the RAP size (stripe spacing) must be positive";
    return false;
  }
  this->Frequency = rap::TwoPi / options.Spacing;
  this->SetFrames(mesh, directions, quarterTurns);
  // What is read is freed before the solves (their memory is the peak).
  std::vector<Vec3>().swap(directions);
  std::vector<int>().swap(quarterTurns);
  Couplings c{ mesh, options, this->Psi };
  this->EdgeWeights(mesh, skipFaces, c.Weight);
  std::vector<char>().swap(skipFaces);
  VertexEdgeLists(mesh, c);
  this->FindProblems(c);
  this->Problems = static_cast<int>(c.Nodes.size());
  GroupLinks(c);
  BigVector<int>().swap(c.NodeProblem); // the solves read each problem's nodes instead
  if (!this->SolveProblems(c, parallelFor, error))
  {
    return false;
  }
  this->Lift(mesh);
  return true;
}

void StripeParameterization::SetFrames(const SurfaceMesh& mesh,
  const std::vector<Vec3>& directions,
  const std::vector<int>& quarterTurns)
{
  // Huge-page memory throughout (BigVector): on big meshes, 4 KiB page faults
  // on fresh buffers would otherwise cost more than the arithmetic.
  const int nv = mesh.NumberOfVertices();
  ResizeFresh(this->X, nv);
  ResizeFresh(this->Y, nv);
  for (int v = 0; v < nv; ++v)
  {
    const Vec3& n = mesh.VertexNormal(v);
    Vec3 x = directions[v] - directions[v].dot(n) * n;
    x = x.norm() > 0.0 ? Vec3(x.normalized()) : Vec3::Zero();
    this->X[v] = x;
    this->Y[v] = n.cross(x);
  }
  ResizeFresh(this->Turns, quarterTurns.size());
  for (size_t h = 0; h < quarterTurns.size(); ++h)
  {
    this->Turns[h] = quarterTurns[h] & 3;
  }
}

void StripeParameterization::EdgeWeights(const SurfaceMesh& mesh,
  const std::vector<char>& skipFaces,
  BigVector<double>& weight) const
{
  // Cotangent weights without the skipped faces, floored at a small positive value
  // so that no vertex is left without neighbours.
  const int nf = mesh.NumberOfFaces();
  const int ne = mesh.NumberOfEdges();
  AssignFresh(weight, ne, 0.0);
  for (int f = 0; f < nf; ++f)
  {
    if (!skipFaces.empty() && skipFaces[f])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double opposite = mesh.CornerAngle(f, (k + 2) % 3);
      weight[mesh.EdgeOf(3 * f + k)] += 0.5 / std::tan(opposite);
    }
  }
  double mean = 0.0;
  for (double w : weight)
  {
    mean += std::max(w, 0.0);
  }
  mean = ne > 0 ? mean / ne : 1.0;
  for (double& w : weight)
  {
    w = std::max(w, 1e-2 * mean);
  }
  // Where the field turns abruptly along an edge (a jump, not a continuous
  // field: by 60 degrees or more once matched), the two ends' stripes cannot
  // agree; coupling them would bend both sides' stripes into broken tiles
  // along the jump. Such edges keep only the floor weight, so each side tiles
  // cleanly up to the jump (FaceCoordinates continues the reference corner's
  // side over the faces on it).
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int i = mesh.From(h), j = mesh.To(h);
    if (!DirectionContinues(mesh, i, this->X[i], j, this->Direction(j, this->Turns[h])))
    {
      weight[e] = 1e-2 * mean;
    }
  }
}

void StripeParameterization::VertexEdgeLists(const SurfaceMesh& mesh, Couplings& c)
{
  // The couplings, sheet by sheet: node 2 v + s is the s sheet of vertex v,
  // link 2 e + s couples the s sheet of edge e's first end to the other end
  // (MakeLink: recomputed where needed rather than stored). The edges at each
  // vertex give each node's links.
  const int nv = mesh.NumberOfVertices();
  const int ne = mesh.NumberOfEdges();
  AssignFresh(c.EdgeStart, nv + 1, 0);
  ResizeFresh(c.VertexEdges, 2 * static_cast<size_t>(ne));
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    ++c.EdgeStart[mesh.From(h) + 1];
    ++c.EdgeStart[mesh.To(h) + 1];
  }
  std::partial_sum(c.EdgeStart.begin(), c.EdgeStart.end(), c.EdgeStart.begin());
  BigVector<int> fill(c.EdgeStart.begin(), c.EdgeStart.end() - 1);
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    c.VertexEdges[fill[mesh.From(h)]++] = e;
    c.VertexEdges[fill[mesh.To(h)]++] = e;
  }
}

void StripeParameterization::FindProblems(Couplings& c) const
{
  // Breadth first over the links: the connected sets of sheets (problems),
  // per node its conjugation label (the spanning tree's links become
  // complex-linear) and the start of inverse iteration, the phase integrated
  // along the tree (x_B = T(x_A), T rotation by omega then conjugation if
  // the link conjugates).
  const SurfaceMesh& mesh = c.Mesh;
  const int nn = 2 * mesh.NumberOfVertices();
  AssignFresh(c.NodeProblem, nn, -1);
  AssignFresh(c.Local, nn, -1);
  AssignFresh(c.Label, nn, char(0));
  AssignFresh(c.Start, nn, Complex(0.0, 0.0));
  BigVector<int> queue;
  queue.reserve(nn);
  for (int seed = 0; seed < nn; ++seed)
  {
    if (c.NodeProblem[seed] >= 0 || !mesh.IsUsedVertex(seed / 2))
    {
      continue;
    }
    const int p = static_cast<int>(c.Nodes.size());
    c.Nodes.emplace_back();
    c.Doubled.push_back(0);
    c.NodeProblem[seed] = p;
    c.Local[seed] = 0;
    c.Start[seed] = Complex(1.0, 0.0);
    c.Nodes.back().push_back(seed);
    queue.clear();
    queue.push_back(seed);
    for (size_t head = 0; head < queue.size(); ++head)
    {
      this->VisitLinks(c, p, queue[head], queue);
    }
  }
}

void StripeParameterization::VisitLinks(Couplings& c, int p, int a, BigVector<int>& queue) const
{
  // The links at node a of problem p: the far end of each joins the problem
  // (label, start, queued) unless it is in already.
  const SurfaceMesh& mesh = c.Mesh;
  BigVector<int>& members = c.Nodes[p];
  const int v = a / 2;
  for (int k = c.EdgeStart[v]; k < c.EdgeStart[v + 1]; ++k)
  {
    // The link of edge e at node a: its s sheet if v is the edge's
    // first end, else the sheet that continues as a's.
    const int e = c.VertexEdges[k];
    const int h = mesh.EdgeHalfEdgeOf(e);
    const bool first = mesh.From(h) == v;
    const int sheet = first ? (a & 1) : (((a & 1) + this->Turns[h]) & 1);
    // The link's far end and whether it conjugates, without its omega
    // (MakeLink's), which only the tree links need.
    const int q = (sheet + this->Turns[h]) & 3;
    const int b = first ? 2 * mesh.To(h) + (q & 1) : 2 * mesh.From(h) + sheet;
    if (c.NodeProblem[b] >= 0)
    {
      // A link that the labels leave antilinear: the double cover.
      if (c.Label[a] ^ c.Label[b] ^ static_cast<char>(q >= 2))
      {
        c.Doubled[p] = 1;
      }
      continue;
    }
    const Link l = this->MakeLink(mesh, c.Weight, 2 * e + sheet);
    c.NodeProblem[b] = p;
    c.Local[b] = static_cast<int>(members.size());
    members.push_back(b);
    c.Label[b] = c.Label[a] ^ static_cast<char>(l.Conjugate);
    if (l.A == a)
    {
      const Complex r = std::polar(1.0, l.Omega) * c.Start[a];
      c.Start[b] = l.Conjugate ? std::conj(r) : r;
    }
    else
    {
      // x_A = exp(-i omega) C(x_B), C conjugation if the link conjugates.
      c.Start[b] = std::polar(1.0, -l.Omega) * (l.Conjugate ? std::conj(c.Start[a]) : c.Start[a]);
    }
    queue.push_back(b);
  }
}

void StripeParameterization::GroupLinks(Couplings& c)
{
  // The links of each problem, contiguous. (A problem whose labels leave an
  // antilinear link, the flips not being a coboundary, needs the double cover:
  // found by FindProblems, as every link not in the tree is met from one of
  // its ends after both are labelled.)
  const SurfaceMesh& mesh = c.Mesh;
  const int np = static_cast<int>(c.Nodes.size());
  const int nl = 2 * mesh.NumberOfEdges();
  AssignFresh(c.LinkStart, np + 1, 0);
  ResizeFresh(c.ProblemLinks, nl);
  for (int k = 0; k < nl; ++k)
  {
    const int a = 2 * mesh.From(mesh.EdgeHalfEdgeOf(k / 2)) + (k & 1);
    if (c.NodeProblem[a] >= 0)
    {
      ++c.LinkStart[c.NodeProblem[a] + 1];
    }
  }
  std::partial_sum(c.LinkStart.begin(), c.LinkStart.end(), c.LinkStart.begin());
  BigVector<int> fill(c.LinkStart.begin(), c.LinkStart.end() - 1);
  for (int k = 0; k < nl; ++k)
  {
    const int a = 2 * mesh.From(mesh.EdgeHalfEdgeOf(k / 2)) + (k & 1);
    if (c.NodeProblem[a] >= 0)
    {
      c.ProblemLinks[fill[c.NodeProblem[a]]++] = k;
    }
  }
}

bool StripeParameterization::SolveProblems(const Couplings& c,
  const ParallelFor& parallelFor,
  std::string& error)
{
  // Solve each problem through parallelFor (each problem's result depends
  // on itself only, so the output does not depend on the split), or one
  // after the other where together they would need more memory than
  // Options::ParallelMemoryBudget.
  const Options& options = c.Settings;
  const int np = static_cast<int>(c.Nodes.size());
  std::vector<std::string> errors(np);
  std::vector<int> iterations(np, 0);
  std::vector<char> multilevel(np, 0);
  double bytes = 0.0;
  for (int p = 0; p < np; ++p)
  {
    const int unknowns = static_cast<int>(c.Nodes[p].size()) * (c.Doubled[p] ? 2 : 1);
    multilevel[p] = options.UseMultilevel(unknowns);
    bytes += multilevel[p] ? this->MultilevelBytes(c, p) : 0.0;
  }
  auto solve = [&](int p) {
    if (!multilevel[p])
    {
      return this->SolveDirect(c, p, errors[p]);
    }
    const bool solved = this->SolveMultilevel(c, p, c.Doubled[p] != 0, iterations[p], errors[p]);
    if (this->OneAfterAnother)
    {
      // Its hierarchy is freed: back to the system before the next problem
      // allocates its own (ReleaseFreeMemory; only here, where memory is
      // short: the pages handed back cost faults when they are used again).
      ReleaseFreeMemory();
    }
    return solved;
  };
  // Largest first, so that the big problems (the u and v sheets) start
  // together and the small ones fill in after them.
  std::vector<int> order(np);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&c](int a, int b) {
    return c.Nodes[a].size() > c.Nodes[b].size();
  });
  std::vector<char> ok(np, 1);
  auto range = [&](int first, int last) {
    for (int k = first; k < last; ++k)
    {
      ok[order[k]] = solve(order[k]);
    }
  };
  this->OneAfterAnother = np > 1 && bytes > options.ParallelMemoryBudget;
  if (this->OneAfterAnother)
  {
    ReleaseFreeMemory(); // what the steps before freed
    range(0, np);
  }
  else
  {
    parallelFor(np, range);
  }
  for (int p = 0; p < np; ++p)
  {
    if (!ok[p])
    {
      error = errors[p];
      return false;
    }
    this->SolverIterations += iterations[p];
    this->MultilevelProblems += multilevel[p];
    this->DoubledProblems += multilevel[p] && c.Doubled[p];
  }
  return true;
}

double StripeParameterization::MultilevelBytes(const Couplings& c, int p)
{
  // The level-0 matrix (a complex value and a column per entry: the
  // diagonal and one coupling per edge at the node's vertex; one copy's
  // rows only, see AssembleMultilevel), about half as much as the whole
  // level-0 matrix again for the coarser levels and the prolongations, and
  // about ten fine-level vectors (the mass, the inverse diagonal, the
  // V-cycle's residual, CG's three and inverse iteration's two, the
  // assembly's scratch).
  double entries = 0.0;
  for (int node : c.Nodes[p])
  {
    const int v = node / 2;
    entries += 1 + c.EdgeStart[v + 1] - c.EdgeStart[v];
  }
  const double copies = c.Doubled[p] ? 2.0 : 1.0;
  const double unknowns = copies * static_cast<double>(c.Nodes[p].size());
  constexpr double entryBytes = sizeof(Complex) + sizeof(int);
  return (1.0 + 0.5 * copies) * entryBytes * entries + 10.0 * sizeof(Complex) * unknowns;
}

void StripeParameterization::AssembleDirect(const Couplings& c,
  int p,
  LinearSolver::Matrix& matrix,
  Eigen::VectorXd& mass) const
{
  // Real 2 x 2-block matrix K = A + sigma M (conjugation is real-linear only),
  // lower triangle.
  const BigVector<int>& members = c.Nodes[p];
  const int m = static_cast<int>(members.size());
  std::vector<double> diagonal(m, 0.0);
  double weightSum = 0.0, areaSum = 0.0;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * static_cast<size_t>(c.LinkStart[p + 1] - c.LinkStart[p]) + 2 * m);
  for (int k = c.LinkStart[p]; k < c.LinkStart[p + 1]; ++k)
  {
    // Energy w |x_B - R x_A|^2: off-diagonal blocks -w R (row B, column A) and
    // its transpose. R = [c -s; s c], then rows negated for conjugation.
    const Link l = this->MakeLink(c.Mesh, c.Weight, c.ProblemLinks[k]);
    const double co = std::cos(l.Omega), si = std::sin(l.Omega);
    double r[2][2] = { { co, -si }, { si, co } };
    if (l.Conjugate)
    {
      r[1][0] = -r[1][0];
      r[1][1] = -r[1][1];
    }
    const int a = c.Local[l.A], b = c.Local[l.B];
    diagonal[a] += l.Weight;
    diagonal[b] += l.Weight;
    weightSum += 2.0 * l.Weight;
    for (int row = 0; row < 2; ++row)
    {
      for (int col = 0; col < 2; ++col)
      {
        if (b > a)
        {
          entries.emplace_back(2 * b + row, 2 * a + col, -l.Weight * r[row][col]);
        }
        else
        {
          entries.emplace_back(2 * a + col, 2 * b + row, -l.Weight * r[row][col]);
        }
      }
    }
  }
  mass.resize(2 * m);
  for (int a = 0; a < m; ++a)
  {
    mass[2 * a] = mass[2 * a + 1] = c.Mesh.VertexArea(members[a] / 2);
    areaSum += mass[2 * a];
  }
  // A tiny shift makes K positive definite (A is only semi-definite).
  const double sigma = areaSum > 0.0 ? 1e-6 * weightSum / areaSum : 1e-6;
  for (int a = 0; a < m; ++a)
  {
    const double d = diagonal[a] + sigma * mass[2 * a];
    entries.emplace_back(2 * a, 2 * a, d);
    entries.emplace_back(2 * a + 1, 2 * a + 1, d);
  }
  matrix.resize(2 * m, 2 * m);
  matrix.setFromTriplets(entries.begin(), entries.end());
}

bool StripeParameterization::SolveDirect(const Couplings& c, int p, std::string& error)
{
  // The real form of the energy (AssembleDirect), factorised once, then
  // inverse iteration with pointwise normalisation.
  const BigVector<int>& members = c.Nodes[p];
  const int m = static_cast<int>(members.size());
  LinearSolver::Matrix matrix;
  Eigen::VectorXd mass;
  this->AssembleDirect(c, p, matrix, mass);
  std::unique_ptr<LinearSolver> solver =
    c.Settings.DirectSolver ? c.Settings.DirectSolver() : NewDirectSolver();
  if (!solver || !solver->Factorize(matrix))
  {
    error = "stripe parameterisation: the linear solver could not factorise the energy matrix";
    return false;
  }
  Eigen::VectorXd x(2 * m);
  for (int a = 0; a < m; ++a)
  {
    x[2 * a] = c.Start[members[a]].real();
    x[2 * a + 1] = c.Start[members[a]].imag();
  }
  const int iterations = std::max(c.Settings.Iterations, 1);
  for (int it = 0; it < iterations; ++it)
  {
    x = solver->Solve(mass.cwiseProduct(x));
    if (!x.allFinite())
    {
      error = "stripe parameterisation: the linear solve produced NaN";
      return false;
    }
    for (int a = 0; a < m; ++a)
    {
      const double r = std::hypot(x[2 * a], x[2 * a + 1]);
      if (r > 0.0)
      {
        x[2 * a] /= r;
        x[2 * a + 1] /= r;
      }
    }
  }
  for (int a = 0; a < m; ++a)
  {
    this->Psi[members[a]] = { x[2 * a], x[2 * a + 1] };
  }
  return true;
}

template<class Visit>
void StripeParameterization::ForEachCoupling(const Couplings& c,
  int p,
  bool doubled,
  Visit&& visit) const
{
  // Complex unknowns y = C^label(x) (C conjugation), and with the double
  // cover also y' = conj(y) as unknowns m..2m-1. A link A -> B asks
  // y_B = exp(i w) y_A (copy s to copy s) when label_A ^ label_B equals its
  // conjugation, else y_B = exp(-i w) y'_A (copy s to the other copy), with
  // w = +-omega by label_A, and the mirror relation for the other copy.
  // visit(A, B, weight, w) for each such coupling, in the unknowns'
  // numbering, without storing them.
  const int m = static_cast<int>(c.Nodes[p].size());
  for (int k = c.LinkStart[p]; k < c.LinkStart[p + 1]; ++k)
  {
    const Link l = this->MakeLink(c.Mesh, c.Weight, c.ProblemLinks[k]);
    const bool anti = (c.Label[l.A] ^ c.Label[l.B] ^ static_cast<char>(l.Conjugate)) != 0;
    const double omega = c.Label[l.A] ? -l.Omega : l.Omega;
    const int a = c.Local[l.A], b = c.Local[l.B];
    if (!anti)
    {
      visit(a, b, l.Weight, omega);
      if (doubled)
      {
        visit(a + m, b + m, l.Weight, -omega);
      }
    }
    else
    {
      visit(a + m, b, l.Weight, -omega);
      visit(a, b + m, l.Weight, omega);
    }
  }
}

void StripeParameterization::MultilevelDiagonal(const Couplings& c,
  int p,
  bool doubled,
  Eigen::VectorXd& diagonal,
  Eigen::VectorXd& mass,
  BigVector<int>& count)
{
  // Every edge at a node's vertex gives the node exactly one link of this
  // problem (and each copy of it one coupling), so the rows' lengths and
  // diagonals come from the edges at the vertex without visiting the links.
  // diagonal: that of K = A + sigma M; count[i + 1]: row i's off-diagonal
  // entries.
  const BigVector<int>& members = c.Nodes[p];
  const int m = static_cast<int>(members.size());
  const int n = (doubled ? 2 : 1) * m;
  ResizeFreshDense(diagonal, n);
  ResizeFreshDense(mass, n);
  ResizeFresh(count, n + 1);
  count[0] = 0;
  double weightSum = 0.0, areaSum = 0.0; // weightSum: the single copy's diagonal, as in the direct path
  for (int a = 0; a < m; ++a)
  {
    const int v = members[a] / 2;
    double w = 0.0;
    for (int k = c.EdgeStart[v]; k < c.EdgeStart[v + 1]; ++k)
    {
      w += c.Weight[c.VertexEdges[k]];
    }
    diagonal[a] = w;
    weightSum += w;
    count[a + 1] = c.EdgeStart[v + 1] - c.EdgeStart[v];
    mass[a] = c.Mesh.VertexArea(v);
    areaSum += mass[a];
  }
  if (doubled)
  {
    diagonal.tail(m) = diagonal.head(m);
    mass.tail(m) = mass.head(m);
    std::copy(count.begin() + 1, count.begin() + 1 + m, count.begin() + 1 + m);
  }
  // The same tiny shift as the direct path.
  const double sigma = areaSum > 0.0 ? 1e-6 * weightSum / areaSum : 1e-6;
  diagonal += sigma * mass;
}

void StripeParameterization::AssembleMultilevel(const Couplings& c,
  int p,
  bool doubled,
  MultilevelSolver::Matrix& matrix,
  Eigen::VectorXd& mass) const
{
  // K = A + sigma M, Hermitian, both triangles, as compressed rows written
  // in place: the counts give each row's room, the diagonal comes first, the
  // couplings are scattered in, and each row is then sorted by column. The
  // double cover's K is [B C; conj(C) conj(B)] (each coupling's mirror in the
  // other copy has the conjugate entries: polar(w, -omega) is
  // conj(polar(w, omega)) bit for bit), so only its first m rows are made,
  // for MultilevelSolver::SetupMirrored: half the memory of the largest
  // matrix of the solve.
  Eigen::VectorXd diagonal;
  BigVector<int> count;
  MultilevelDiagonal(c, p, doubled, diagonal, mass, count);
  const int n = static_cast<int>(diagonal.size());
  const int rows = doubled ? n / 2 : n;
  for (int i = 0; i < rows; ++i)
  {
    count[i + 1] += count[i] + 1; // and the diagonal
  }
  matrix.resize(rows, n);
  ResizeFreshEntries(matrix, count[rows]);
  int* outer = matrix.outerIndexPtr();
  int* inner = matrix.innerIndexPtr();
  Complex* value = matrix.valuePtr();
  std::copy(count.begin(), count.begin() + rows + 1, outer);
  count.resize(rows + 1);
  for (int i = 0; i < rows; ++i)
  {
    inner[count[i]] = i;
    value[count[i]++] = diagonal[i];
  }
  this->ForEachCoupling(c, p, doubled, [&](int a, int b, double w, double omega) {
    // Energy w |y_B - R y_A|^2: entry -w R at (B, A), -w conj(R) at (A, B).
    const Complex r = std::polar(w, omega);
    if (b < rows)
    {
      inner[count[b]] = a;
      value[count[b]++] = -r;
    }
    if (a < rows)
    {
      inner[count[a]] = b;
      value[count[a]++] = -std::conj(r);
    }
  });
  SortRowsByColumn(matrix);
}

bool StripeParameterization::SolveMultilevel(const Couplings& c,
  int p,
  bool doubled,
  int& iterations,
  std::string& error)
{
  // The energy in the unknowns of ForEachCoupling, its hierarchy, then
  // inverse iteration with loose warm-started solves (IterateMultilevel).
  MultilevelSolver::Matrix matrix;
  Eigen::VectorXd mass;
  this->AssembleMultilevel(c, p, doubled, matrix, mass);
  MultilevelSolver solver;
  solver.GetOptions().Tolerance = c.Settings.Tolerance;
  solver.GetOptions().MaximumIterations = std::max(c.Settings.SolverIterations, 1);
  solver.GetOptions().SmoothProlongation = c.Settings.SmoothProlongation;
  const bool ready = doubled ? solver.SetupMirrored(std::move(matrix), error)
                             : solver.Setup(std::move(matrix), error);
  if (!ready)
  {
    error = "stripe parameterisation: " + error;
    return false;
  }
  return this->IterateMultilevel(c, p, doubled, mass, solver, iterations, error);
}

bool StripeParameterization::IterateMultilevel(const Couplings& c,
  int p,
  bool doubled,
  const Eigen::VectorXd& mass,
  MultilevelSolver& solver,
  int& iterations,
  std::string& error)
{
  // Unit-modulus start in the unknowns' frames. The iterate y lives in x
  // (no vector of its own): b = M y and y^H M y are taken from it before the
  // solve overwrites it, and the normalisation writes the next y back into x.
  const BigVector<int>& members = c.Nodes[p];
  const int m = static_cast<int>(members.size());
  const int n = static_cast<int>(mass.size());
  MultilevelSolver::Vector b, x;
  ResizeFreshDense(b, n);
  ResizeFreshDense(x, n);
  for (int a = 0; a < m; ++a)
  {
    const Complex s = c.Start[members[a]];
    x[a] = c.Label[members[a]] ? std::conj(s) : s;
    if (doubled)
    {
      x[a + m] = std::conj(x[a]);
    }
  }
  const int steps = std::max(c.Settings.Iterations, 1);
  iterations = 0;
  double lambda = 0.0;
  for (int it = 0; it < steps; ++it)
  {
    b = mass.cwiseProduct(x);
    const double yMy = x.dot(b).real();
    // Warm start: were y an eigenvector of K relative to M with eigenvalue
    // lambda, the solution would be y / lambda. lambda is estimated from the
    // last solve (y_old^H M y_old / y_old^H M x); the first solve starts at 0.
    if (lambda > 0.0)
    {
      x = x / lambda; // complex / real, as y / lambda was (not /=, a complex division)
    }
    const MultilevelSolver::Start from =
      lambda > 0.0 ? MultilevelSolver::Start::Guess : MultilevelSolver::Start::Zero;
    if (!solver.Solve(b, x, from, error))
    {
      error = "stripe parameterisation: " + error;
      return false;
    }
    iterations += solver.Iterations();
    if (!x.allFinite())
    {
      error = "stripe parameterisation: the linear solve produced NaN";
      return false;
    }
    const double yMx = std::abs(b.dot(x));
    lambda = yMx > 0.0 ? yMy / yMx : 0.0;
    // Back to the conjugate-symmetric subspace (the double cover's solution
    // keeps it up to rounding), then unit modulus: the next y, in place.
    for (int a = 0; a < m; ++a)
    {
      Complex v = doubled ? 0.5 * (x[a] + std::conj(x[a + m])) : x[a];
      const double r = std::sqrt(std::norm(v)); // not std::abs (hypot): no overflow here
      v = r > 0.0 ? v / r : v;
      x[a] = v;
      if (doubled)
      {
        x[a + m] = std::conj(v);
      }
    }
  }
  for (int a = 0; a < m; ++a)
  {
    this->Psi[members[a]] = c.Label[members[a]] ? std::conj(x[a]) : x[a];
  }
  return true;
}

void StripeParameterization::Lift(const SurfaceMesh& mesh)
{
  // Unwrap each sheet along the edges where the direction is continuous
  // (breadth first), so that neighbouring faces can share corner values.
  const int nv = mesh.NumberOfVertices();
  AssignFresh(this->Lifted, 2 * static_cast<size_t>(nv), std::nan(""));
  BigVector<char> done(nv, 0);
  std::queue<int> queue;
  for (int seed = 0; seed < nv; ++seed)
  {
    if (done[seed] || !mesh.IsUsedVertex(seed))
    {
      continue;
    }
    done[seed] = 1;
    this->Lifted[2 * seed] = std::arg(this->Phase(seed, 0));
    this->Lifted[2 * seed + 1] = std::arg(this->Phase(seed, 1));
    queue.push(seed);
    while (!queue.empty())
    {
      const int i = queue.front();
      queue.pop();
      for (int k = 0; k < mesh.NumberOfFanFaces(i); ++k)
      {
        const int f = mesh.SpokeFace(i, k);
        const Triangle& t = mesh.Face(f);
        const int a = t[0] == i ? 0 : (t[1] == i ? 1 : 2);
        for (int b : { (a + 1) % 3, (a + 2) % 3 })
        {
          const int j = t[b];
          if (done[j] || this->Turn(f, a, b) != 0)
          {
            continue;
          }
          done[j] = 1;
          this->Lifted[2 * j] = this->Lifted[2 * i] + this->Increment(mesh, i, 0, j, 0);
          this->Lifted[2 * j + 1] = this->Lifted[2 * i + 1] + this->Increment(mesh, i, 1, j, 1);
          queue.push(j);
        }
      }
    }
  }
}

// Long by design: one face's corner phases, the jump and stretch test and
// the fallback to the reference corner's continued stripes all work on the
// same three corners' values.
bool StripeParameterization::FaceCoordinates(const SurfaceMesh& mesh,
  int f,
  int reference,
  int q,
  std::array<Eigen::Vector2d, 3>& uv,
  bool continueAcrossJumps) const
{
  const Triangle& t = mesh.Face(f);
  const int r = reference;
  const int r1 = (r + 1) % 3, r2 = (r + 2) % 3;
  int qc[3];
  qc[r] = q & 3;
  qc[r1] = (q + this->Turn(f, r, r1)) & 3;
  qc[r2] = (q + this->Turn(f, r, r2)) & 3;
  // Corners across a jump of the field from the reference corner (see
  // Compute) have the phases of the other side of the jump. Where with them
  // the face winds or its tile is stretched or squeezed by more than 1.5
  // times, those corners take the reference's stripes continued over the
  // face instead, so that the face is a whole piece of the reference
  // corner's tiles. (Not with continueAcrossJumps false, as next to a
  // singularity, where the field turns as fast: there the corners' own
  // phases keep the face continuous with its neighbours.)
  bool across[3] = { false, false, false };
  bool anyAcross = false;
  for (int c : { r1, r2 })
  {
    across[c] = continueAcrossJumps &&
                !DirectionContinues(
                  mesh, t[r], this->Direction(t[r], qc[r]), t[c], this->Direction(t[c], qc[c]));
    anyAcross = anyAcross || across[c];
  }
  const Vec3 p = mesh.Point(t[r]);
  Eigen::Matrix<double, 3, 2> edges;
  edges.col(0) = mesh.Point(t[r1]) - p;
  edges.col(1) = mesh.Point(t[r2]) - p;
  const Eigen::Matrix2d gram = edges.transpose() * edges;
  double alpha[2][3];
  // The corners' values (continuing the reference's stripes over the corners
  // across a jump, or not); true where they wind or stretch the tile.
  auto corners = [&](bool continueReference) {
    bool bad = false;
    for (int sheet = 0; sheet < 2; ++sheet)
    {
      const int i = t[r];
      alpha[sheet][r] = std::arg(this->Phase(i, qc[r] + sheet));
      // Start from the lifted value where the reference corner's own frame is used.
      if (qc[r] == 0 && !std::isnan(this->Lifted[2 * i + sheet]))
      {
        alpha[sheet][r] = this->Lifted[2 * i + sheet];
      }
      for (int c : { r1, r2 })
      {
        alpha[sheet][c] =
          continueReference && across[c]
            ? alpha[sheet][r] +
                this->Frequency * this->Direction(i, qc[r] + sheet).dot(edges.col(c == r1 ? 0 : 1))
            : alpha[sheet][r] + this->Increment(mesh, i, qc[r] + sheet, t[c], qc[c] + sheet);
      }
      if (!continueReference)
      {
        const double closing = alpha[sheet][r1] +
                               this->Increment(mesh, t[r1], qc[r1] + sheet, t[r2], qc[r2] + sheet) -
                               alpha[sheet][r2];
        bad = bad || std::lround(closing / rap::TwoPi) != 0;
        if (anyAcross)
        {
          // The tile's period along the gradient against the spacing.
          const Eigen::Vector2d d(
            alpha[sheet][r1] - alpha[sheet][r], alpha[sheet][r2] - alpha[sheet][r]);
          const double ratio = this->Frequency / (edges * gram.ldlt().solve(d)).norm();
          bad = bad || !(ratio > 1.0 / 1.5 && ratio < 1.5);
        }
      }
      // Corners in their own frames take their lifted values when these agree.
      for (int c : { r1, r2 })
      {
        const double lifted = this->Lifted[2 * t[c] + sheet];
        if (qc[c] == 0 && qc[r] == 0 && std::abs(lifted - alpha[sheet][c]) < 1e-6)
        {
          alpha[sheet][c] = lifted;
        }
      }
    }
    return bad;
  };
  bool winds = corners(false);
  if (winds && anyAcross)
  {
    corners(true);
    winds = false;
  }
  for (int c = 0; c < 3; ++c)
  {
    uv[c] = Eigen::Vector2d(alpha[0][c], alpha[1][c]) / rap::TwoPi;
  }
  return !winds;
}

} // namespace rap
