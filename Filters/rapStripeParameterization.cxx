#include "rapStripeParameterization.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>

namespace rap
{

namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

struct UnionFind
{
  std::vector<int> Parent;
  explicit UnionFind(int n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int Find(int a)
  {
    while (this->Parent[a] != a)
    {
      a = this->Parent[a] = this->Parent[this->Parent[a]];
    }
    return a;
  }
  void Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

// One coupling of the energy: node B's phase should be R(node A's phase), with
// R = rotation by Omega, followed by conjugation if Conjugate.
struct Link
{
  int A, B;
  double Weight, Omega;
  bool Conjugate;
};
}

std::complex<double> StripeParameterization::Phase(int v, int q) const
{
  q &= 3;
  const std::complex<double>& p = this->Psi[2 * v + (q & 1)];
  return q >= 2 ? std::conj(p) : p;
}

double StripeParameterization::Increment(const SurfaceMesh& mesh, int i, int qi, int j, int qj) const
{
  auto direction = [this](int v, int q) -> Vec3 {
    q &= 3;
    const Vec3& d = (q & 1) ? this->Y[v] : this->X[v];
    return q >= 2 ? Vec3(-d) : d;
  };
  const Vec3 e = mesh.Point(j) - mesh.Point(i);
  const double omega = 0.5 * this->Frequency * (direction(i, qi).dot(e) + direction(j, qj).dot(e));
  // The phase difference closest to omega.
  return omega -
    std::arg(std::polar(1.0, omega) * this->Phase(i, qi) * std::conj(this->Phase(j, qj)));
}

int StripeParameterization::Turn(int f, int from, int to) const
{
  return to == (from + 1) % 3 ? this->Turns[3 * f + from] : (4 - this->Turns[3 * f + to]) & 3;
}

bool StripeParameterization::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
  const std::vector<int>& quarterTurns, const std::vector<char>& skipFaces, const Options& options,
  std::string& error)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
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
  this->Frequency = kTwoPi / options.Spacing;
  this->X.resize(nv);
  this->Y.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    const Vec3& n = mesh.VertexNormal(v);
    Vec3 x = directions[v] - directions[v].dot(n) * n;
    x = x.norm() > 0.0 ? Vec3(x.normalized()) : Vec3::Zero();
    this->X[v] = x;
    this->Y[v] = n.cross(x);
  }
  this->Turns = quarterTurns;
  for (int& t : this->Turns)
  {
    t &= 3;
  }

  // Cotangent weights without the skipped faces, floored at a small positive value
  // so that no vertex is left without neighbours.
  const int ne = mesh.NumberOfEdges();
  std::vector<double> weight(ne, 0.0);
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

  // The couplings, sheet by sheet: node 2 v + s is the s sheet of vertex v.
  auto forEachLink = [&](auto&& visit) {
    for (int e = 0; e < ne; ++e)
    {
      const int h = mesh.EdgeHalfEdgeOf(e);
      const int i = mesh.From(h), j = mesh.To(h);
      for (int s = 0; s < 2; ++s)
      {
        const int q = (s + this->Turns[h]) & 3;
        const Vec3 e3 = mesh.Point(j) - mesh.Point(i);
        const Vec3 di = s ? this->Y[i] : this->X[i];
        const Vec3 dj = ((q & 1) ? this->Y[j] : this->X[j]) * (q >= 2 ? -1.0 : 1.0);
        const double omega = 0.5 * this->Frequency * (di.dot(e3) + dj.dot(e3));
        visit(Link{ 2 * i + s, 2 * j + (q & 1), weight[e], omega, q >= 2 });
      }
    }
  };
  UnionFind sets(2 * nv);
  std::vector<double> diagonal(2 * nv, 0.0);
  forEachLink([&](const Link& l) {
    sets.Join(l.A, l.B);
    diagonal[l.A] += l.Weight;
    diagonal[l.B] += l.Weight;
  });
  std::vector<int> problem(2 * nv, -1), local(2 * nv, -1), size;
  std::vector<int> root(2 * nv, -1);
  for (int node = 0; node < 2 * nv; ++node)
  {
    if (!mesh.IsUsedVertex(node / 2))
    {
      continue;
    }
    const int r = sets.Find(node);
    if (root[r] < 0)
    {
      root[r] = static_cast<int>(size.size());
      size.push_back(0);
    }
    problem[node] = root[r];
    local[node] = size[root[r]]++;
  }
  this->Problems = static_cast<int>(size.size());

  // Lower triangles of the 2 x 2-block matrices K = A + sigma M.
  std::vector<Eigen::VectorXi> perColumn(size.size());
  for (size_t p = 0; p < size.size(); ++p)
  {
    perColumn[p] = Eigen::VectorXi::Ones(2 * size[p]);
  }
  forEachLink([&](const Link& l) {
    const int a = std::min(local[l.A], local[l.B]);
    perColumn[problem[l.A]][2 * a] += 2;
    perColumn[problem[l.A]][2 * a + 1] += 2;
  });
  std::vector<LinearSolver::Matrix> matrices(size.size());
  std::vector<double> weightSum(size.size(), 0.0), areaSum(size.size(), 0.0);
  for (int node = 0; node < 2 * nv; ++node)
  {
    if (problem[node] >= 0)
    {
      weightSum[problem[node]] += diagonal[node];
      areaSum[problem[node]] += mesh.VertexArea(node / 2);
    }
  }
  for (size_t p = 0; p < size.size(); ++p)
  {
    matrices[p].resize(2 * size[p], 2 * size[p]);
    matrices[p].reserve(perColumn[p]);
  }
  forEachLink([&](const Link& l) {
    // Energy w |x_B - R x_A|^2: off-diagonal blocks -w R (row B, column A) and
    // its transpose. R = [c -s; s c], then rows negated for conjugation.
    LinearSolver::Matrix& m = matrices[problem[l.A]];
    const double c = std::cos(l.Omega), s = std::sin(l.Omega);
    double r[2][2] = { { c, -s }, { s, c } };
    if (l.Conjugate)
    {
      r[1][0] = -r[1][0];
      r[1][1] = -r[1][1];
    }
    const int a = local[l.A], b = local[l.B];
    for (int row = 0; row < 2; ++row)
    {
      for (int col = 0; col < 2; ++col)
      {
        if (b > a)
        {
          m.insert(2 * b + row, 2 * a + col) = -l.Weight * r[row][col];
        }
        else
        {
          m.insert(2 * a + col, 2 * b + row) = -l.Weight * r[row][col];
        }
      }
    }
  });
  std::vector<double> sigma(size.size());
  for (size_t p = 0; p < size.size(); ++p)
  {
    // A tiny shift makes K positive definite (A is only semi-definite).
    sigma[p] = areaSum[p] > 0.0 ? 1e-6 * weightSum[p] / areaSum[p] : 1e-6;
  }
  for (int node = 0; node < 2 * nv; ++node)
  {
    if (problem[node] >= 0)
    {
      const int p = problem[node], a = local[node];
      const double d = diagonal[node] + sigma[p] * mesh.VertexArea(node / 2);
      matrices[p].insert(2 * a, 2 * a) = d;
      matrices[p].insert(2 * a + 1, 2 * a + 1) = d;
    }
  }

  // Inverse iteration per problem, from a fixed pseudo-random start.
  this->Psi.assign(2 * nv, std::complex<double>(0.0, 0.0));
  std::vector<std::vector<int>> nodes(size.size());
  for (int node = 0; node < 2 * nv; ++node)
  {
    if (problem[node] >= 0)
    {
      nodes[problem[node]].push_back(node);
    }
  }
  for (size_t p = 0; p < size.size(); ++p)
  {
    matrices[p].makeCompressed();
    std::unique_ptr<LinearSolver> solver = options.Solver ? options.Solver() : NewDirectSolver();
    if (!solver || !solver->Factorize(matrices[p]))
    {
      error = "stripe parameterisation: the linear solver could not factorise the energy matrix";
      return false;
    }
    const int m = size[p];
    Eigen::VectorXd mass(2 * m), x(2 * m);
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    for (int a = 0; a < m; ++a)
    {
      mass[2 * a] = mass[2 * a + 1] = mesh.VertexArea(nodes[p][a] / 2);
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      const double angle = kTwoPi * static_cast<double>(seed >> 11) / 9007199254740992.0;
      x[2 * a] = std::cos(angle);
      x[2 * a + 1] = std::sin(angle);
    }
    const int iterations = std::max(options.Iterations, 1);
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
        if (it + 1 < iterations && r > 0.0)
        {
          x[2 * a] /= r;
          x[2 * a + 1] /= r;
        }
      }
    }
    for (int a = 0; a < m; ++a)
    {
      this->Psi[nodes[p][a]] = { x[2 * a], x[2 * a + 1] };
    }
  }
  this->Lift(mesh);
  return true;
}

void StripeParameterization::Lift(const SurfaceMesh& mesh)
{
  // Unwrap each sheet along the edges where the direction is continuous
  // (breadth first), so that neighbouring faces can share corner values.
  const int nv = mesh.NumberOfVertices();
  this->Lifted.assign(2 * nv, std::nan(""));
  std::vector<char> done(nv, 0);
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

bool StripeParameterization::FaceCoordinates(
  const SurfaceMesh& mesh, int f, int reference, int q, std::array<Eigen::Vector2d, 3>& uv) const
{
  const Triangle& t = mesh.Face(f);
  const int r = reference;
  const int r1 = (r + 1) % 3, r2 = (r + 2) % 3;
  int qc[3];
  qc[r] = q & 3;
  qc[r1] = (q + this->Turn(f, r, r1)) & 3;
  qc[r2] = (q + this->Turn(f, r, r2)) & 3;
  bool winds = false;
  double alpha[2][3];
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
        alpha[sheet][r] + this->Increment(mesh, i, qc[r] + sheet, t[c], qc[c] + sheet);
    }
    const double closing = alpha[sheet][r1] +
      this->Increment(mesh, t[r1], qc[r1] + sheet, t[r2], qc[r2] + sheet) - alpha[sheet][r2];
    winds = winds || std::lround(closing / kTwoPi) != 0;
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
  for (int c = 0; c < 3; ++c)
  {
    uv[c] = Eigen::Vector2d(alpha[0][c], alpha[1][c]) / kTwoPi;
  }
  return !winds;
}

} // namespace rap
