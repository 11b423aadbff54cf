#include "rapFieldConnection.h"

#include "rapMath.h"

#include <algorithm>
#include <cmath>

namespace rap
{

namespace
{
// Largest fan a boundary frame keeps at its true size (see the header).
constexpr double kMaxBoundaryFan = 1.5 * rap::Pi;

double PositiveAngle(double a)
{
  a = std::fmod(a, rap::TwoPi);
  return a < 0.0 ? a + rap::TwoPi : a;
}

// Cotangent weight of the edge between v and its spoke k.
double SpokeWeight(const SurfaceMesh& mesh, int v, int k)
{
  const int w = mesh.Spoke(v, k);
  int f = mesh.SpokeFace(v, k);
  if (f < 0)
  {
    f = mesh.SpokeFace(v, k - 1); // the last spoke of a boundary fan
  }
  for (int c = 0; c < 3; ++c)
  {
    const int h = 3 * f + c;
    const int a = mesh.From(h), b = mesh.To(h);
    if ((a == v && b == w) || (a == w && b == v))
    {
      return mesh.CotanWeight(mesh.EdgeOf(h));
    }
  }
  return 0.0;
}
}

FieldConnection::FieldConnection(const SurfaceMesh& mesh)
  : Surface(&mesh)
  , Intrinsic(mesh)
{
  const int nv = mesh.NumberOfVertices();
  this->Scales.assign(nv, 1.0);
  this->ScaleRatios.assign(nv, 1.0);
  for (int v = 0; v < nv; ++v)
  {
    if (!mesh.IsUsedVertex(v))
    {
      continue;
    }
    if (mesh.IsBoundaryVertex(v))
    {
      const double theta = mesh.AngleSum(v);
      this->Scales[v] = std::min(1.0, kMaxBoundaryFan / theta);
      this->ScaleRatios[v] = this->Scales[v] / mesh.AngleScale(v);
    }
    else
    {
      this->Scales[v] = mesh.AngleScale(v);
    }
  }
  if (this->Intrinsic.IsMesh())
  {
    this->SpokesFromMesh();
  }
  else
  {
    this->SpokesFromIntrinsicEdges();
  }
}

void FieldConnection::SpokesFromMesh()
{
  const SurfaceMesh& mesh = *this->Surface;
  const int nv = mesh.NumberOfVertices();
  this->Begin.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    this->Begin[v + 1] = this->Begin[v] + mesh.NumberOfSpokes(v);
  }
  const int spokes = this->Begin[nv];
  this->Neighbours.resize(spokes);
  this->Weights.resize(spokes);
  this->Transports.resize(spokes);
  for (int v = 0; v < nv; ++v)
  {
    for (int k = 0; k < mesh.NumberOfSpokes(v); ++k)
    {
      const int s = this->Begin[v] + k;
      const int w = mesh.Spoke(v, k);
      this->Neighbours[s] = w;
      // The mesh is Delaunay (IntrinsicTriangulation::Tolerance): its own
      // weights, exactly, however close to zero.
      this->Weights[s] = SpokeWeight(mesh, v, k);
      const double back = this->SpokeFrameAngle(w, mesh.SpokeIndex(w, v));
      this->Transports[s] = back + rap::Pi - this->SpokeFrameAngle(v, k);
    }
  }
}

namespace
{
// An edge of the operator seen from one end: the other end, weight, transport.
struct Spoke
{
  int To;
  double Weight, Transport;
};

// The operator's edges on the mesh's vertices (From[k] to Edges[k].To) and
// the stars of the inserted vertices, which EliminateInserted folds in.
struct OperatorEdges
{
  int Vertices; // the mesh's; inserted ones are numbered from here on
  std::vector<int> From;
  std::vector<Spoke> Edges;
  std::vector<std::vector<Spoke>> Inserted;

  void Add(int a, int b, double w, double rho)
  {
    if (a < this->Vertices && b < this->Vertices)
    {
      this->From.push_back(a);
      this->Edges.push_back({ b, w, rho });
      return;
    }
    // A loop at an inserted vertex (two edges to one vertex) has no weight
    // that is the same for every symmetry order; it is dropped.
    if (a >= this->Vertices && a != b)
    {
      this->Inserted[a - this->Vertices].push_back({ b, w, rho });
    }
    if (b >= this->Vertices && a != b)
    {
      this->Inserted[b - this->Vertices].push_back({ a, w, -rho });
    }
  }

  // The star-mesh transform of each inserted vertex F in turn: its
  // neighbours i, j get an edge of weight w_i w_j / sum w, transport
  // rho_iF + rho_Fj (the Schur complement of F's row).
  void EliminateInserted()
  {
    for (int k = 0; k < static_cast<int>(this->Inserted.size()); ++k)
    {
      const std::vector<Spoke> star = std::move(this->Inserted[k]);
      double total = 0.0;
      for (const Spoke& s : star)
      {
        total += s.Weight;
        if (s.To >= this->Vertices) // forget the way back to F
        {
          auto& back = this->Inserted[s.To - this->Vertices];
          const int self = this->Vertices + k;
          back.erase(std::remove_if(
                       back.begin(), back.end(), [self](const Spoke& t) { return t.To == self; }),
            back.end());
        }
      }
      for (size_t i = 0; total > 0.0 && i < star.size(); ++i)
      {
        for (size_t j = i + 1; j < star.size(); ++j)
        {
          this->Add(star[i].To, star[j].To, star[i].Weight * star[j].Weight / total,
            star[j].Transport - star[i].Transport);
        }
      }
    }
  }
};
}

void FieldConnection::SpokesFromIntrinsicEdges()
{
  // The intrinsic edges between mesh vertices, then each inserted boundary
  // vertex eliminated exactly (see the header). Weights stay non-negative,
  // so the operator stays positive semi-definite. An inserted vertex's frame
  // has scale 1 (a straight boundary point, as the boundary frames here).
  const IntrinsicTriangulation& idt = this->Intrinsic;
  const int nv = this->Surface->NumberOfVertices();
  OperatorEdges edges;
  edges.Vertices = nv;
  edges.Inserted.resize(idt.NumberOfInsertedVertices());
  auto scale = [&](int v) { return v < nv ? this->Scales[v] : 1.0; };
  for (int e = 0; e < idt.NumberOfEdges(); ++e)
  {
    const IntrinsicTriangulation::Edge edge = idt.GetEdge(e);
    const double thetaA = scale(edge.A) * edge.AngleA;
    const double thetaB = scale(edge.B) * edge.AngleB;
    edges.Add(edge.A, edge.B, std::max(0.0, edge.Weight), thetaB + rap::Pi - thetaA);
  }
  edges.EliminateInserted();

  this->Begin.assign(nv + 1, 0);
  for (size_t k = 0; k < edges.Edges.size(); ++k)
  {
    ++this->Begin[edges.From[k] + 1];
    ++this->Begin[edges.Edges[k].To + 1];
  }
  for (int v = 0; v < nv; ++v)
  {
    this->Begin[v + 1] += this->Begin[v];
  }
  const size_t spokes = 2 * edges.Edges.size();
  this->Neighbours.resize(spokes);
  this->Weights.resize(spokes);
  this->Transports.resize(spokes);
  std::vector<int> fill(this->Begin.begin(), this->Begin.end() - 1);
  for (size_t k = 0; k < edges.Edges.size(); ++k)
  {
    const int a = edges.From[k];
    const Spoke& s = edges.Edges[k];
    const int sa = fill[a]++, sb = fill[s.To]++;
    this->Neighbours[sa] = s.To;
    this->Weights[sa] = s.Weight;
    this->Transports[sa] = s.Transport;
    this->Neighbours[sb] = a;
    this->Weights[sb] = s.Weight;
    this->Transports[sb] = -s.Transport;
  }
}

double FieldConnection::SpokeFrameAngle(int v, int k) const
{
  return this->ScaleRatios[v] * this->Surface->SpokeAngle(v, k);
}

void FieldConnection::GetBoundaryFan(int v, BoundaryFan& fan) const
{
  const SurfaceMesh& mesh = *this->Surface;
  const int n = mesh.NumberOfSpokes(v);
  fan.Psi.resize(n);
  fan.Theta.resize(n);
  Vec3 b1, b2;
  mesh.TangentBasis(v, b1, b2);
  bool monotone = true;
  for (int k = 0; k < n; ++k)
  {
    fan.Theta[k] = this->SpokeFrameAngle(v, k);
    const Vec3 e = mesh.Point(mesh.Spoke(v, k)) - mesh.Point(v);
    fan.Psi[k] = k == 0 ? 0.0 : PositiveAngle(std::atan2(e.dot(b2), e.dot(b1)));
    monotone = monotone && (k == 0 || fan.Psi[k] > fan.Psi[k - 1]);
  }
  if (!monotone)
  {
    // A fan that folds over itself in projection: use the frame angles, which
    // keeps both maps bijective (as SurfaceMesh does).
    fan.Psi = fan.Theta;
  }
}

bool FieldConnection::DirectionAngle(int v, const Vec3& direction, double& angle) const
{
  const SurfaceMesh& mesh = *this->Surface;
  if (!mesh.IsBoundaryVertex(v))
  {
    return mesh.DirectionAngle(v, direction, angle);
  }
  Vec3 b1, b2;
  mesh.TangentBasis(v, b1, b2);
  const double x = direction.dot(b1), y = direction.dot(b2);
  // |(x, y)| > 1e-12 |direction|, squared: std::hypot's care for overflow
  // costs more than the rest of this test on every vertex of a field.
  if (!(x * x + y * y > 1e-24 * direction.squaredNorm()))
  {
    return false;
  }
  const double psi = PositiveAngle(std::atan2(y, x));
  BoundaryFan fan;
  this->GetBoundaryFan(v, fan);
  const int last = static_cast<int>(fan.Psi.size()) - 1;
  for (int k = 0; k < last; ++k)
  {
    if (psi <= fan.Psi[k + 1])
    {
      const double t = (psi - fan.Psi[k]) / (fan.Psi[k + 1] - fan.Psi[k]);
      angle = fan.Theta[k] + t * (fan.Theta[k + 1] - fan.Theta[k]);
      return true;
    }
  }
  // Outside the surface: the rest of the circle, linearly.
  const double t = (psi - fan.Psi[last]) / (rap::TwoPi - fan.Psi[last]);
  angle = fan.Theta[last] + t * (rap::TwoPi - fan.Theta[last]);
  return true;
}

Vec3 FieldConnection::DirectionVector(int v, double angle) const
{
  const SurfaceMesh& mesh = *this->Surface;
  if (!mesh.IsBoundaryVertex(v))
  {
    return mesh.DirectionVector(v, angle);
  }
  const double a = PositiveAngle(angle);
  BoundaryFan fan;
  this->GetBoundaryFan(v, fan);
  const int last = static_cast<int>(fan.Psi.size()) - 1;
  double psi = 0.0;
  int k = 0;
  while (k < last && a > fan.Theta[k + 1])
  {
    ++k;
  }
  if (k < last)
  {
    const double t = (a - fan.Theta[k]) / (fan.Theta[k + 1] - fan.Theta[k]);
    psi = fan.Psi[k] + t * (fan.Psi[k + 1] - fan.Psi[k]);
  }
  else
  {
    const double t = (a - fan.Theta[last]) / (rap::TwoPi - fan.Theta[last]);
    psi = fan.Psi[last] + t * (rap::TwoPi - fan.Psi[last]);
  }
  Vec3 b1, b2;
  mesh.TangentBasis(v, b1, b2);
  return std::cos(psi) * b1 + std::sin(psi) * b2;
}

FieldConnection::Complex FieldConnection::PowerFromVector(
  int v, const Vec3& vector, int symmetry) const
{
  const SurfaceMesh& mesh = *this->Surface;
  if (!mesh.IsUsedVertex(v))
  {
    return 0.0;
  }
  const Vec3& n = mesh.VertexNormal(v);
  const Vec3 t = vector - vector.dot(n) * n;
  const double r = t.norm();
  if (!(r > 0.0))
  {
    return 0.0;
  }
  const Vec3 u = t / r;
  const Vec3 e = n.cross(u);
  Complex sum = 0.0;
  for (int k = 0; k < symmetry; ++k)
  {
    const double a = rap::TwoPi * k / symmetry;
    double phi = 0.0;
    if (this->DirectionAngle(v, std::cos(a) * u + std::sin(a) * e, phi))
    {
      sum += std::polar(1.0, symmetry * phi);
    }
  }
  const double length = std::abs(sum);
  return length > 0.0 ? r * sum / length : Complex(0.0);
}

FieldConnection::Complex FieldConnection::PowerFromTensor(
  int v, const Eigen::Matrix3d& tensor, int symmetry) const
{
  const SurfaceMesh& mesh = *this->Surface;
  if (!mesh.IsUsedVertex(v))
  {
    return 0.0;
  }
  Vec3 b1, b2;
  mesh.TangentBasis(v, b1, b2);
  // The tangential tensor P S P in the orthonormal basis (b1, b2); its
  // traceless part as (T11 - T22) / 2 + i T12 (algorithms.md section 2).
  const double t11 = b1.dot(tensor * b1);
  const double t22 = b2.dot(tensor * b2);
  const double t12 = b1.dot(tensor * b2);
  const Complex c(0.5 * (t11 - t22), t12);
  const double r = std::abs(c);
  if (!(r > 0.0))
  {
    return 0.0;
  }
  const double major = 0.5 * std::arg(c);
  return this->PowerFromVector(v, r * (std::cos(major) * b1 + std::sin(major) * b2), symmetry);
}

Vec3 FieldConnection::DirectionFromPower(int v, Complex z, int symmetry) const
{
  const double target = std::arg(z);
  Vec3 d = this->DirectionVector(v, target / symmetry);
  if (symmetry == 1 || !this->Surface->IsUsedVertex(v))
  {
    return d; // DirectionAngle and DirectionVector are exact inverses
  }
  // Invert the symmetric average along the tangent-plane angle psi: its
  // argument grows with slope about N (up to the frame map's small
  // distortion) and is piecewise smooth, so secant steps converge in a few.
  Vec3 b1, b2;
  this->Surface->TangentBasis(v, b1, b2);
  auto error = [&](double psi) {
    const Vec3 direction = std::cos(psi) * b1 + std::sin(psi) * b2;
    return WrapAngle(std::arg(this->PowerFromVector(v, direction, symmetry)) - target);
  };
  double psi0 = std::atan2(d.dot(b2), d.dot(b1));
  double e0 = error(psi0);
  double psi1 = psi0 - e0 / symmetry;
  for (int iteration = 0; iteration < 20 && std::abs(e0) > 1e-14; ++iteration)
  {
    const double e1 = error(psi1);
    const double slope = (e1 - e0) / (psi1 - psi0);
    psi0 = psi1;
    e0 = e1;
    if (std::abs(e1) <= 1e-14 || !(slope > 0.0))
    {
      break;
    }
    psi1 = psi1 - e1 / slope;
  }
  return std::cos(psi0) * b1 + std::sin(psi0) * b2;
}

int FieldConnection::FaceIndex(int f, const std::vector<Complex>& z, int symmetry) const
{
  const SurfaceMesh& mesh = *this->Surface;
  const Triangle& t = mesh.Face(f);
  double holonomy = -rap::Pi;
  double jumps = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const int v = t[k];
    const int j = t[(k + 1) % 3];
    holonomy += this->Scales[v] * mesh.CornerAngle(f, k);
    // The transport across the mesh's own edge (the operator's edge may have
    // been flipped): the same frames, so the same formula.
    const double transport = this->SpokeFrameAngle(j, mesh.SpokeIndex(j, v)) + rap::Pi -
      this->SpokeFrameAngle(v, mesh.SpokeIndex(v, j));
    jumps += WrapAngle(std::arg(z[j]) - std::arg(z[v]) - symmetry * transport);
  }
  return static_cast<int>(std::lround((jumps + symmetry * holonomy) / rap::TwoPi));
}

} // namespace rap
