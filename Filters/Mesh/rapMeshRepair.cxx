#include "rapMeshRepair.h"

#include "rapUnionFind.h" // roots are the smallest ids of their sets

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace rap
{

namespace
{
// One face's side k (from corner k to corner k + 1) on the undirected edge (Lo, Hi).
struct EdgeUse
{
  int Lo, Hi, Face, Slot;
  bool operator<(const EdgeUse& o) const
  {
    return std::tie(this->Lo, this->Hi, this->Face) < std::tie(o.Lo, o.Hi, o.Face);
  }
};

// vertexOf(face, corner) gives the vertex ids the edges are keyed by.
template <typename VertexOf>
std::vector<EdgeUse> SortedEdgeUses(int faces, VertexOf vertexOf)
{
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<size_t>(faces));
  for (int f = 0; f < faces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = vertexOf(f, k), b = vertexOf(f, (k + 1) % 3);
      uses.push_back({ std::min(a, b), std::max(a, b), f, k });
    }
  }
  std::sort(uses.begin(), uses.end());
  return uses;
}

// Calls group(begin, end) for every run of uses of one undirected edge.
template <typename Group>
void ForEachEdge(const std::vector<EdgeUse>& uses, Group group)
{
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].Lo == uses[i].Lo && uses[j].Hi == uses[i].Hi)
    {
      ++j;
    }
    group(i, j);
    i = j;
  }
}

int CornerOf(const Triangle& t, int v)
{
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}

double SquaredDiagonal(const std::vector<Vec3>& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).squaredNorm();
}

// SurfaceMesh::Build's test, so that both drop the same faces.
bool HasArea(const std::vector<Vec3>& points, const Triangle& t, double diag2)
{
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
  {
    return false;
  }
  const Vec3& a = points[t[0]];
  const Vec3& b = points[t[1]];
  const Vec3& c = points[t[2]];
  const double twiceArea = (b - a).cross(c - a).norm();
  const double longest =
    std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
  return twiceArea > 1e-12 * longest && twiceArea > 1e-24 * diag2;
}

bool Validate(
  const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, std::string& error)
{
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (!points[v].allFinite())
    {
      error = "point " + std::to_string(v) + " has a NaN or infinite coordinate";
      return false;
    }
  }
  const int np = static_cast<int>(points.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (triangles[t][k] < 0 || triangles[t][k] >= np)
      {
        error = "triangle " + std::to_string(t) + " refers to point " +
          std::to_string(triangles[t][k]) + ", which does not exist";
        return false;
      }
    }
  }
  return true;
}

// A hash grid of cell size four times `tolerance` over some points: Visit
// looks only in the cells that the tolerance ball around a point touches
// (on average 3.4 of them, where cells of the tolerance's size need 27).
class PointGrid
{
public:
  PointGrid(const std::vector<Vec3>& points, double tolerance)
    : Points(points)
    , Tolerance(tolerance > 0.0 ? tolerance : 0.0)
    , Cell(tolerance > 0.0 ? 4.0 * tolerance : 1.0)
  {
  }
  // Calls near(q) for each inserted point q within the tolerance of p.
  template <typename Near>
  void Visit(int p, Near near) const
  {
    // The ball's cell range per axis, widened by a hair so that rounding in
    // x -/+ tolerance cannot leave out a cell that a point within the
    // tolerance lies in.
    const double reach = 1.000001 * this->Tolerance;
    const Key lo = this->CellOf(this->Points[p] - Vec3::Constant(reach));
    const Key hi = this->CellOf(this->Points[p] + Vec3::Constant(reach));
    for (std::int64_t x = lo.X; x <= hi.X; ++x)
    {
      for (std::int64_t y = lo.Y; y <= hi.Y; ++y)
      {
        for (std::int64_t z = lo.Z; z <= hi.Z; ++z)
        {
          auto it = this->Cells.find(Key{ x, y, z });
          if (it == this->Cells.end())
          {
            continue;
          }
          for (int q : it->second)
          {
            if ((this->Points[q] - this->Points[p]).squaredNorm() <=
              this->Tolerance * this->Tolerance)
            {
              near(q);
            }
          }
        }
      }
    }
  }
  void Insert(int p) { this->Cells[this->CellOf(this->Points[p])].push_back(p); }

private:
  struct Key
  {
    std::int64_t X, Y, Z;
    bool operator==(const Key& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
  };
  struct KeyHash
  {
    size_t operator()(const Key& k) const
    {
      return static_cast<size_t>(k.X * 73856093) ^ static_cast<size_t>(k.Y * 19349663) ^
        static_cast<size_t>(k.Z * 83492791);
    }
  };
  Key CellOf(const Vec3& point) const
  {
    const Vec3 x = point / this->Cell;
    return Key{ static_cast<std::int64_t>(std::floor(x.x())),
      static_cast<std::int64_t>(std::floor(x.y())), static_cast<std::int64_t>(std::floor(x.z())) };
  }
  const std::vector<Vec3>& Points;
  double Tolerance, Cell;
  std::unordered_map<Key, std::vector<int>, KeyHash> Cells;
};


// The steps of RepairTriangles, in order, on one soup (see the header).
class Repairer
{
public:
  Repairer(const std::vector<Vec3>& points)
    : Points(points)
    , Diagonal2(SquaredDiagonal(points))
  {
  }
  void DropDegenerate(const std::vector<Triangle>& triangles);
  void Weld(double tolerance);
  void DropDuplicates();
  void Glue();
  void Orient();
  bool Separate(std::string& error);
  void Output(RepairedTriangles& out) const;
  int NumberOfFaces() const { return static_cast<int>(this->Faces.size()); }

private:
  struct Join
  {
    int F, KF, G, KG; // face F's side KF is glued to face G's side KG
    bool Cut;
  };
  void Compact(const std::vector<char>& keep);
  void PairFlattest(const std::vector<EdgeUse>& uses, size_t begin, size_t end);
  void AddJoin(const EdgeUse& a, const EdgeUse& b);
  void AssignSheets();
  int CutNextTo(int face, int slot);
  std::vector<EdgeUse> FinalEdgeUses() const;

  const std::vector<Vec3>& Points;
  double Diagonal2;
  std::vector<Triangle> Faces;
  std::vector<int> Origin;
  std::vector<int> Representative;
  std::vector<int> Dropped; // the corners of the faces dropped for no area
  std::vector<Join> Joins;
  std::vector<int> JoinOfSide; // per side 3 f + k: its join, or -1
  std::vector<char> Flipped;
  std::vector<int> CornerVertex; // per corner 3 f + k: its vertex in the result
  std::vector<int> Copies;       // per extra vertex: the point it copies

public:
  RepairReport Report;
};

void Repairer::DropDegenerate(const std::vector<Triangle>& triangles)
{
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    if (HasArea(this->Points, triangles[t], this->Diagonal2))
    {
      this->Faces.push_back(triangles[t]);
      this->Origin.push_back(static_cast<int>(t));
    }
    else
    {
      ++this->Report.ZeroAreaFaces;
      this->Dropped.insert(this->Dropped.end(), triangles[t].begin(), triangles[t].end());
    }
  }
}

void Repairer::Compact(const std::vector<char>& keep)
{
  size_t kept = 0;
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    if (keep[f])
    {
      this->Faces[kept] = this->Faces[f];
      this->Origin[kept++] = this->Origin[f];
    }
  }
  this->Faces.resize(kept);
  this->Origin.resize(kept);
}

void Repairer::Weld(double tolerance)
{
  // Candidates: the points on edges that do not have exactly two faces, and
  // those that only dropped faces used (the collapsed copies of a pole),
  // which welding gives the value of the point they coincide with.
  const std::vector<EdgeUse> uses =
    SortedEdgeUses(this->NumberOfFaces(), [this](int f, int k) { return this->Faces[f][k]; });
  std::vector<char> candidate(this->Points.size(), 0);
  ForEachEdge(uses, [&](size_t begin, size_t end) {
    if (end - begin != 2)
    {
      candidate[uses[begin].Lo] = candidate[uses[begin].Hi] = 1;
    }
  });
  std::vector<char> used(this->Points.size(), 0);
  for (const Triangle& t : this->Faces)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (int p : this->Dropped)
  {
    candidate[p] = candidate[p] || !used[p];
  }
  std::vector<int> candidates;
  for (size_t p = 0; p < candidate.size(); ++p)
  {
    if (candidate[p])
    {
      candidates.push_back(static_cast<int>(p));
    }
  }
  this->Representative = WeldMap(this->Points, candidates, tolerance * std::sqrt(this->Diagonal2));
  for (size_t p = 0; p < this->Points.size(); ++p)
  {
    this->Report.WeldedPoints += this->Representative[p] != static_cast<int>(p) ? 1 : 0;
  }
  if (this->Report.WeldedPoints == 0)
  {
    return;
  }
  // Faces that welding collapses (two corners in one cluster) have no area.
  std::vector<char> keep(this->Faces.size(), 1);
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    for (int& v : this->Faces[f])
    {
      v = this->Representative[v];
    }
    keep[f] = HasArea(this->Points, this->Faces[f], this->Diagonal2) ? 1 : 0;
    this->Report.ZeroAreaFaces += keep[f] ? 0 : 1;
  }
  this->Compact(keep);
}

void Repairer::DropDuplicates()
{
  std::vector<std::pair<Triangle, int>> keys(this->Faces.size());
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    Triangle t = this->Faces[f];
    std::sort(t.begin(), t.end());
    keys[f] = { t, static_cast<int>(f) };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> keep(this->Faces.size(), 1);
  for (size_t i = 1; i < keys.size(); ++i)
  {
    if (keys[i].first == keys[i - 1].first)
    {
      keep[keys[i].second] = 0; // a later copy (keys sort by face within a key)
      ++this->Report.DuplicateFaces;
    }
  }
  if (this->Report.DuplicateFaces > 0)
  {
    this->Compact(keep);
  }
}

void Repairer::AddJoin(const EdgeUse& a, const EdgeUse& b)
{
  this->JoinOfSide[3 * a.Face + a.Slot] = this->JoinOfSide[3 * b.Face + b.Slot] =
    static_cast<int>(this->Joins.size());
  this->Joins.push_back({ a.Face, a.Slot, b.Face, b.Slot, false });
}

void Repairer::Glue()
{
  this->JoinOfSide.assign(3 * this->Faces.size(), -1);
  const std::vector<EdgeUse> uses =
    SortedEdgeUses(this->NumberOfFaces(), [this](int f, int k) { return this->Faces[f][k]; });
  ForEachEdge(uses, [&](size_t begin, size_t end) {
    if (end - begin == 2)
    {
      this->AddJoin(uses[begin], uses[begin + 1]);
    }
    else if (end - begin > 2)
    {
      ++this->Report.NonManifoldEdges;
      this->PairFlattest(uses, begin, end);
    }
  });
}

void Repairer::PairFlattest(const std::vector<EdgeUse>& uses, size_t begin, size_t end)
{
  // Each face's "wing": the unit direction from the edge into the face. Two
  // faces of one smooth sheet have nearly opposite wings; orientation that
  // already agrees breaks near-ties.
  const Vec3& a = this->Points[uses[begin].Lo];
  const Vec3 axis = (this->Points[uses[begin].Hi] - a).normalized();
  std::vector<Vec3> wing;
  for (size_t i = begin; i < end; ++i)
  {
    const Triangle& t = this->Faces[uses[i].Face];
    const Vec3 x = this->Points[t[(uses[i].Slot + 2) % 3]] - a;
    wing.push_back((x - x.dot(axis) * axis).normalized());
  }
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = begin; i < end; ++i)
  {
    for (size_t j = i + 1; j < end; ++j)
    {
      const bool opposite =
        this->Faces[uses[i].Face][uses[i].Slot] != this->Faces[uses[j].Face][uses[j].Slot];
      const double score = -wing[i - begin].dot(wing[j - begin]) + (opposite ? 0.1 : 0.0);
      pairs.emplace_back(-score, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used(end - begin, 0);
  for (const auto& p : pairs)
  {
    const size_t i = std::get<1>(p), j = std::get<2>(p);
    if (!used[i - begin] && !used[j - begin])
    {
      used[i - begin] = used[j - begin] = 1;
      this->AddJoin(uses[i], uses[j]);
    }
  }
}

void Repairer::Orient()
{
  // Breadth first over the glued sides: flip[f] = 1 reverses face f. Two
  // glued sides agree when they run opposite ways; where a cycle of glued
  // faces cannot agree (a non-orientable component) the side is cut.
  const int nf = this->NumberOfFaces();
  std::vector<int> flip(nf, -1);
  std::vector<int> queue;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    queue.assign(1, seed);
    flip[seed] = 0;
    for (size_t next = 0; next < queue.size(); ++next)
    {
      const int f = queue[next];
      for (int k = 0; k < 3; ++k)
      {
        const int j = this->JoinOfSide[3 * f + k];
        if (j < 0 || this->Joins[j].Cut)
        {
          continue;
        }
        const Join& join = this->Joins[j];
        const bool first = join.F == f && join.KF == k;
        const int g = first ? join.G : join.F, kg = first ? join.KG : join.KF;
        const int want = flip[f] ^ (this->Faces[f][k] == this->Faces[g][kg] ? 1 : 0);
        if (flip[g] < 0)
        {
          flip[g] = want;
          queue.push_back(g);
        }
        else if (flip[g] != want)
        {
          this->Joins[j].Cut = true;
          ++this->Report.OrientationCuts;
        }
      }
    }
    // Keep the orientation most of the component's faces already have.
    const size_t flipped =
      std::count_if(queue.begin(), queue.end(), [&](int f) { return flip[f]; });
    if (2 * flipped > queue.size())
    {
      for (int f : queue)
      {
        flip[f] ^= 1;
      }
    }
  }
  this->Flipped.assign(flip.begin(), flip.end());
  this->Report.ReorientedFaces =
    static_cast<int>(std::count(this->Flipped.begin(), this->Flipped.end(), 1));
}

void Repairer::AssignSheets()
{
  // Corners of one point joined through glued sides form a sheet; the first
  // sheet (in corner order) keeps the point's id, the others get copies.
  const int nf = this->NumberOfFaces();
  UnionFind corners(3 * nf);
  for (const Join& j : this->Joins)
  {
    if (!j.Cut)
    {
      const int u = this->Faces[j.F][j.KF], w = this->Faces[j.F][(j.KF + 1) % 3];
      corners.Join(3 * j.F + j.KF, 3 * j.G + CornerOf(this->Faces[j.G], u));
      corners.Join(3 * j.F + (j.KF + 1) % 3, 3 * j.G + CornerOf(this->Faces[j.G], w));
    }
  }
  const int np = static_cast<int>(this->Points.size());
  std::vector<int> sheetVertex(3 * nf, -1);
  std::vector<char> taken(np, 0), split(np, 0);
  this->Copies.clear();
  this->CornerVertex.assign(3 * nf, -1);
  for (int c = 0; c < 3 * nf; ++c)
  {
    const int root = corners.Find(c); // the set's smallest corner: met first
    if (sheetVertex[root] < 0)
    {
      const int u = this->Faces[c / 3][c % 3];
      if (!taken[u])
      {
        taken[u] = 1;
        sheetVertex[root] = u;
      }
      else
      {
        sheetVertex[root] = np + static_cast<int>(this->Copies.size());
        this->Copies.push_back(u);
        split[u] = 1;
      }
    }
    this->CornerVertex[c] = sheetVertex[root];
  }
  this->Report.SplitPoints = static_cast<int>(std::count(split.begin(), split.end(), 1));
}

int Repairer::CutNextTo(int face, int slot)
{
  // Cutting the face's other side at either end of this one gives that end
  // its own vertex, so the face no longer shares both ends with another.
  for (int other : { (slot + 2) % 3, (slot + 1) % 3 })
  {
    const int j = this->JoinOfSide[3 * face + other];
    if (j >= 0 && !this->Joins[j].Cut)
    {
      this->Joins[j].Cut = true;
      return 1;
    }
  }
  return 0;
}

bool Repairer::Separate(std::string& error)
{
  for (int pass = 0; pass < 100; ++pass)
  {
    this->AssignSheets();
    const std::vector<EdgeUse> uses = SortedEdgeUses(
      this->NumberOfFaces(), [this](int f, int k) { return this->CornerVertex[3 * f + k]; });
    int cuts = 0;
    ForEachEdge(uses, [&](size_t begin, size_t end) {
      if (end - begin < 2)
      {
        return;
      }
      // Sides on one pair of vertices: a glued pair may stay, or else the
      // first side; every other one is separated.
      size_t keepA = begin, keepB = begin;
      for (size_t i = begin; i < end && keepA == keepB; ++i)
      {
        const int j = this->JoinOfSide[3 * uses[i].Face + uses[i].Slot];
        for (size_t m = begin; j >= 0 && !this->Joins[j].Cut && m < end; ++m)
        {
          const Join& join = this->Joins[j];
          if (m != i &&
            ((join.F == uses[m].Face && join.KF == uses[m].Slot) ||
              (join.G == uses[m].Face && join.KG == uses[m].Slot)))
          {
            keepA = i;
            keepB = m;
          }
        }
      }
      for (size_t i = begin; i < end; ++i)
      {
        cuts += i == keepA || i == keepB ? 0 : this->CutNextTo(uses[i].Face, uses[i].Slot);
      }
    });
    if (cuts == 0)
    {
      return true;
    }
    this->Report.SeparationCuts += cuts;
  }
  error = "the mesh's sheets could not be separated along its non-manifold edges";
  return false;
}

void Repairer::Output(RepairedTriangles& out) const
{
  const int np = static_cast<int>(this->Points.size());
  out.Points = this->Points;
  for (int p : this->Copies)
  {
    out.Points.push_back(this->Points[p]);
  }
  out.Triangles.resize(this->Faces.size());
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    Triangle& t = out.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      t[k] = this->CornerVertex[3 * f + k];
    }
    if (this->Flipped[f])
    {
      std::swap(t[1], t[2]);
    }
  }
  out.Origin = this->Origin;
  out.VertexOfPoint = this->Representative;
  out.PointOfVertex.resize(np + this->Copies.size());
  std::iota(out.PointOfVertex.begin(), out.PointOfVertex.begin() + np, 0);
  std::copy(this->Copies.begin(), this->Copies.end(), out.PointOfVertex.begin() + np);
  out.Report = this->Report;
}

} // namespace

std::vector<int> WeldMap(const std::vector<Vec3>& points,
  const std::vector<int>& candidates,
  double tolerance,
  bool withNearby)
{
  UnionFind clusters(static_cast<int>(points.size()));
  PointGrid grid(points, tolerance);
  for (int p : candidates)
  {
    grid.Visit(p, [&](int q) { clusters.Join(p, q); });
    grid.Insert(p);
  }
  if (withNearby)
  {
    std::vector<char> candidate(points.size(), 0);
    for (int p : candidates)
    {
      candidate[p] = 1;
    }
    for (size_t p = 0; p < points.size(); ++p)
    {
      if (!candidate[p])
      {
        const int point = static_cast<int>(p);
        grid.Visit(point, [&](int q) { clusters.Join(point, q); });
      }
    }
  }
  std::vector<int> representative(points.size());
  for (size_t p = 0; p < points.size(); ++p)
  {
    representative[p] = clusters.Find(static_cast<int>(p));
  }
  return representative;
}

bool RepairTriangles(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  RepairedTriangles& out, std::string& error, double weldTolerance)
{
  out = RepairedTriangles();
  if (!Validate(points, triangles, error))
  {
    return false;
  }
  Repairer repair(points);
  repair.DropDegenerate(triangles);
  repair.Weld(weldTolerance);
  repair.DropDuplicates();
  if (repair.NumberOfFaces() == 0)
  {
    error =
      triangles.empty() ? "the mesh has no triangles" : "every triangle of the mesh has zero area";
    return false;
  }
  repair.Glue();
  repair.Orient();
  if (!repair.Separate(error))
  {
    return false;
  }
  repair.Output(out);
  return true;
}

bool RepairReport::Empty() const
{
  return this->WeldedPoints == 0 && this->ZeroAreaFaces == 0 && this->DuplicateFaces == 0 &&
    this->NonManifoldEdges == 0 && this->SplitPoints == 0 && this->OrientationCuts == 0 &&
    this->SeparationCuts == 0 && this->ReorientedFaces == 0;
}

std::string RepairReport::Describe() const
{
  std::string text;
  auto add = [&text](int count, const char* verb, const char* noun, const char* tail) {
    if (count > 0)
    {
      text += (text.empty() ? "" : ", ") + std::string(verb) + " " + std::to_string(count) + " " +
        noun + (count == 1 ? "" : "s") + tail;
    }
  };
  add(this->WeldedPoints, "welded", "seam point", "");
  add(this->ZeroAreaFaces, "dropped", "zero-area face", "");
  add(this->DuplicateFaces, "dropped", "duplicate face", "");
  add(this->NonManifoldEdges, "split", "non-manifold edge", "");
  add(this->SplitPoints, "split", "point", " into one vertex per sheet");
  add(this->OrientationCuts, "cut", "edge", " where the surface cannot be oriented");
  add(this->SeparationCuts, "cut", "more edge", " to keep sheets apart");
  add(this->ReorientedFaces, "reoriented", "face", " to agree with the rest");
  return text.empty() ? text : "repaired the mesh: " + text;
}

bool HasCoincidentPoints(
  const std::vector<Vec3>& points, const std::vector<int>& candidates, double tolerance)
{
  PointGrid grid(points, tolerance);
  bool found = false;
  for (int p : candidates)
  {
    grid.Visit(p, [&](int q) { found = found || q != p; });
    if (found)
    {
      return true;
    }
    grid.Insert(p);
  }
  return false;
}

bool HasPillowFaces(const SurfaceMesh& mesh)
{
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int t0 = mesh.Twin(3 * f), t1 = mesh.Twin(3 * f + 1), t2 = mesh.Twin(3 * f + 2);
    if (t0 >= 0 && t1 >= 0 && t2 >= 0 && t0 / 3 == t1 / 3 && t1 / 3 == t2 / 3)
    {
      return true;
    }
  }
  return false;
}

} // namespace rap
