#include "rapMultilevelSolver.h"

#include "rapHugePages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rap
{

struct MultilevelSolver::Level
{
  // The matrix, or with Mirrored only its first half of the rows (the double
  // cover's form, see SetupMirrored): row i + h is then row i conjugated with
  // its columns moved by h (mod 2 h), and Split gives per stored row its
  // first entry with a column of h or more.
  Matrix A;
  bool Mirrored = false;
  BigVector<int> Split;
  Eigen::VectorXd InverseDiagonal;
  // Per row, the end of its entries left of the diagonal (columns below the
  // row's index): rows are sorted by column, so these come first. Empty
  // when a row is not sorted (the sweep then tests every entry).
  BigVector<int> LowerEnd;
  Matrix P; // prolongation to this level from the next coarser one (restriction: P^H)
  // Scratch vectors of the V-cycle at this level.
  Vector Residual, CoarseRhs, CoarseX;
};

namespace
{
using Complex = MultilevelSolver::Complex;
using Matrix = MultilevelSolver::Matrix;
using Vector = MultilevelSolver::Vector;

/**
 * The rows of a level's matrix in increasing column order: those stored, or,
 * for a mirrored level (Half > 0), the stored half and its mirror. For a
 * mirrored row i + h the stored row i is read from Split[i] to its end, then
 * from its start: its columns moved by h, its values conjugated (the
 * diagonal, real, as it is), the order in which the whole matrix would store
 * them. Entries are numbered as in the whole matrix (q), so per-entry tables
 * (strong connections) keep their layout.
 */
struct RowView
{
  const int* Outer;
  const int* Inner;
  const Complex* Value;
  int Stored;   // stored rows
  int Half = 0; // mirrored: h = Stored; 0: plain
  const int* Split = nullptr;

  explicit RowView(const Matrix& a)
    : Outer(a.outerIndexPtr())
    , Inner(a.innerIndexPtr())
    , Value(a.valuePtr())
    , Stored(static_cast<int>(a.rows()))
  {}
  RowView(const Matrix& a, const BigVector<int>& split)
    : RowView(a)
  {
    this->Half = this->Stored;
    this->Split = split.data();
  }
  int Size() const { return this->Half > 0 ? 2 * this->Half : this->Stored; }
  int Entries() const { return (this->Half > 0 ? 2 : 1) * this->Outer[this->Stored]; }
  /** Where row i starts in the whole matrix's storage. */
  int Begin(int i) const
  {
    return i < this->Stored ? this->Outer[i]
                            : this->Outer[this->Stored] + this->Outer[i - this->Half];
  }
  /** f(q, column, value) for each entry of row i, in increasing column order. */
  template<class F>
  void ForEach(int i, F&& f) const
  {
    if (i < this->Stored)
    {
      for (int p = this->Outer[i]; p < this->Outer[i + 1]; ++p)
      {
        f(p, this->Inner[p], this->Value[p]);
      }
      return;
    }
    const int r = i - this->Half;
    int q = this->Begin(i);
    for (int p = this->Split[r]; p < this->Outer[r + 1]; ++p)
    {
      f(q++, this->Inner[p] - this->Half, std::conj(this->Value[p]));
    }
    for (int p = this->Outer[r]; p < this->Split[r]; ++p)
    {
      f(q++,
        this->Inner[p] + this->Half,
        this->Inner[p] == r ? this->Value[p] : std::conj(this->Value[p]));
    }
  }
};

RowView ViewOf(const Matrix& a, bool mirrored, const BigVector<int>& split)
{
  return mirrored ? RowView(a, split) : RowView(a);
}

/** The whole matrix of a view (a mirrored level where it has to be whole: a single level,
 * smoothing). */
Matrix Whole(const RowView& rows)
{
  const int n = rows.Size();
  Matrix whole(n, n);
  ResizeFreshEntries(whole, rows.Entries());
  int* outer = whole.outerIndexPtr();
  int* inner = whole.innerIndexPtr();
  Complex* value = whole.valuePtr();
  for (int i = 0; i < n; ++i)
  {
    outer[i] = rows.Begin(i);
    rows.ForEach(i, [&](int q, int j, const Complex& v) {
      inner[q] = j;
      value[q] = v;
    });
  }
  outer[n] = rows.Entries();
  return whole;
}

/**
 * y = A x for a mirrored level, with the operations of Eigen's row-major
 * product (each row's sum from zero in storage order, then added to a zero
 * times one), so that y has the bits that A x with the whole matrix has.
 */
void MultiplyMirrored(const RowView& rows, const Vector& x, Vector& y)
{
  const int n = rows.Size();
  ResizeFreshDense(y, n);
  const Complex* xs = x.data();
  Complex* ys = y.data();
  const Complex one(1.0);
  for (int i = 0; i < n; ++i)
  {
    Complex sum(0);
    rows.ForEach(i, [&](int, int j, const Complex& v) { sum += v * xs[j]; });
    Complex out(0);
    out += one * sum;
    ys[i] = out;
  }
}

Eigen::VectorXd DiagonalOf(const RowView& a)
{
  Eigen::VectorXd d;
  ResizeFreshDense(d, a.Size());
  d.setZero();
  for (int i = 0; i < a.Size(); ++i)
  {
    a.ForEach(i, [&](int, int j, const Complex& v) {
      if (j == i)
      {
        d[i] = v.real();
      }
    });
  }
  return d;
}

// Strong connections: entry q of row i (column j != i) with
// |a_ij|^2 >= threshold^2 a_ii a_jj.
BigVector<char> StrongEntries(const RowView& a, const Eigen::VectorXd& diagonal, double threshold)
{
  BigVector<char> strong(static_cast<size_t>(a.Entries()), 0);
  const double t2 = threshold * threshold;
  for (int i = 0; i < a.Size(); ++i)
  {
    a.ForEach(i, [&](int q, int j, const Complex& v) {
      strong[q] = j != i && std::norm(v) >= t2 * diagonal[i] * diagonal[j];
    });
  }
  return strong;
}

// Greedy aggregation with transport phases (see the header). Fills aggregate
// and phase per row; returns the number of aggregates.
// Long by design: the three passes (roots, joins, the rest) share the
// aggregate and phase tables and the transport rule.
int Aggregate(const RowView& a,
  const BigVector<char>& strong,
  BigVector<int>& aggregate,
  BigVector<Complex>& phase)
{
  const int n = a.Size();
  // Transport from row i to its column j along entry a_ij: z_j = this * z_i.
  auto transport = [](const Complex& v) { return -std::conj(v) / std::abs(v); };

  aggregate.assign(n, -1);
  phase.assign(n, Complex(1.0));
  int count = 0;
  // Pass 1: roots whose strong neighbourhood is still free.
  for (int i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0)
    {
      continue;
    }
    bool free = true;
    bool any = false;
    a.ForEach(i, [&](int q, int j, const Complex&) {
      // (Past the first taken neighbour nothing changes: the row is no root.)
      if (free && strong[q])
      {
        any = true;
        free = aggregate[j] < 0;
      }
    });
    if (!free || !any)
    {
      continue;
    }
    aggregate[i] = count;
    a.ForEach(i, [&](int q, int j, const Complex& v) {
      if (strong[q])
      {
        aggregate[j] = count;
        phase[j] = transport(v);
      }
    });
    ++count;
  }
  // Pass 2: join the strongest neighbour's aggregate (from pass 1 only, so
  // aggregates do not grow into long chains).
  const BigVector<int> first = aggregate;
  for (int i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0)
    {
      continue;
    }
    int best = -1;
    Complex bestValue(0.0);
    double bestStrength = 0.0;
    a.ForEach(i, [&](int q, int j, const Complex& v) {
      if (strong[q] && first[j] >= 0 && std::norm(v) > bestStrength)
      {
        best = j;
        bestValue = v;
        bestStrength = std::norm(v);
      }
    });
    if (best >= 0)
    {
      aggregate[i] = first[best];
      // Row i, column j: z_i = (-a_ij / |a_ij|) z_j.
      phase[i] = -bestValue / std::abs(bestValue) * phase[best];
    }
  }
  // Pass 3: what is left forms aggregates of its own.
  for (int i = 0; i < n; ++i)
  {
    if (aggregate[i] >= 0)
    {
      continue;
    }
    aggregate[i] = count;
    phase[i] = 1.0;
    a.ForEach(i, [&](int q, int j, const Complex& v) {
      if (strong[q] && aggregate[j] < 0)
      {
        aggregate[j] = count;
        phase[j] = transport(v);
      }
    });
    ++count;
  }
  return count;
}

// Sort the entries [begin, end) of a compressed row by column.
void SortRow(
  int* inner, Complex* value, int begin, int end, std::vector<std::pair<int, Complex>>& scratch)
{
  scratch.clear();
  for (int p = begin; p < end; ++p)
  {
    scratch.emplace_back(inner[p], value[p]);
  }
  std::sort(scratch.begin(), scratch.end(),
    [](const std::pair<int, Complex>& x, const std::pair<int, Complex>& y) {
      return x.first < y.first;
    });
  for (int p = begin; p < end; ++p)
  {
    inner[p] = scratch[p - begin].first;
    value[p] = scratch[p - begin].second;
  }
}

/** P_tent(i, aggregate[i]) = phase[i]: one entry per row. */
Matrix TentativeProlongation(
  const BigVector<int>& aggregate, const BigVector<Complex>& phase, int coarse)
{
  const int n = static_cast<int>(aggregate.size());
  Matrix result(n, coarse);
  ResizeFreshEntries(result, n);
  int* outer = result.outerIndexPtr();
  for (int i = 0; i < n; ++i)
  {
    outer[i] = i;
    result.innerIndexPtr()[i] = aggregate[i];
    result.valuePtr()[i] = phase[i];
  }
  outer[n] = n;
  return result;
}

/**
 * P = (I - omega D_F^-1 A_F) P_tent with P_tent(i, aggregate[i]) = phase[i].
 * A_F is A without its weak entries, lumped into the diagonal along the
 * transport (a_ii - |a_ij|), as is usual for smoothed aggregation: it keeps
 * P and the coarse matrices sparse where the problem is anisotropic.
 */
// Long by design: the counting and filling passes of one sparse product,
// kept together so that only entries that exist are allocated (see below).
Matrix SmoothedProlongation(const Matrix& a, const BigVector<char>& strong,
  const BigVector<int>& aggregate, const BigVector<Complex>& phase, int coarse)
{
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const Complex* value = a.valuePtr();
  Eigen::VectorXd filtered;
  ResizeFreshDense(filtered, n);
  double rho = 0.0; // Gershgorin bound of the spectral radius of D_F^-1 A_F
  for (int i = 0; i < n; ++i)
  {
    double diagonal = 0.0, offDiagonal = 0.0, weak = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
    {
      if (inner[p] == i)
      {
        diagonal += value[p].real();
      }
      else if (strong[p])
      {
        offDiagonal += std::abs(value[p]);
      }
      else
      {
        weak += std::abs(value[p]);
      }
    }
    // Lumping may not make the diagonal vanish (rows dominated by a data term
    // keep theirs anyway).
    filtered[i] = std::max(diagonal - weak, 0.5 * diagonal);
    rho = std::max(rho, (filtered[i] + offDiagonal) / filtered[i]);
  }
  const double omega = 4.0 / (3.0 * rho);

  // Count first: allocating an upper bound would touch (zero) memory that
  // is never used, which costs more than this pass.
  BigVector<int> position(coarse, -1);
  long long entries = 0;
  for (int i = 0; i < n; ++i)
  {
    auto count = [&](int column) {
      if (position[column] != i)
      {
        position[column] = i;
        ++entries;
      }
    };
    for (int p = outer[i]; p < outer[i + 1]; ++p)
    {
      if (inner[p] == i || strong[p])
      {
        count(aggregate[inner[p]]);
      }
    }
    count(aggregate[i]);
  }
  Matrix result(n, coarse);
  ResizeFreshEntries(result, static_cast<Eigen::Index>(entries));
  int* pOuter = result.outerIndexPtr();
  int* pInner = result.innerIndexPtr();
  Complex* pValue = result.valuePtr();
  std::fill(position.begin(), position.end(), -1);
  std::vector<std::pair<int, Complex>> scratch;
  int fill = 0;
  for (int i = 0; i < n; ++i)
  {
    const int begin = fill;
    pOuter[i] = begin;
    auto add = [&](int column, Complex v) {
      if (position[column] < begin)
      {
        position[column] = fill;
        pInner[fill] = column;
        pValue[fill++] = v;
      }
      else
      {
        pValue[position[column]] += v;
      }
    };
    const double scale = omega / filtered[i];
    double weak = 0.0;
    for (int p = outer[i]; p < outer[i + 1]; ++p)
    {
      const int j = inner[p];
      if (j == i || strong[p])
      {
        add(aggregate[j], -scale * value[p] * phase[j]);
      }
      else
      {
        weak += std::abs(value[p]);
      }
    }
    // The lumped weak entries act on z_i itself.
    add(aggregate[i], (1.0 + scale * weak) * phase[i]);
    SortRow(pInner, pValue, begin, fill, scratch);
  }
  pOuter[n] = fill;
  return result;
}

/**
 * P^H as compressed rows, written straight into fresh (huge-page) storage:
 * a count per column of P, then its rows in order, so that each row of the
 * result comes out sorted.
 */
Matrix AdjointOf(const Matrix& p)
{
  const int n = static_cast<int>(p.rows());
  const int nc = static_cast<int>(p.cols());
  const int* pOuter = p.outerIndexPtr();
  const int* pInner = p.innerIndexPtr();
  const Complex* pValue = p.valuePtr();
  Matrix r(nc, n);
  ResizeFreshEntries(r, p.nonZeros());
  int* rOuter = r.outerIndexPtr();
  int* rInner = r.innerIndexPtr();
  Complex* rValue = r.valuePtr();
  std::fill(rOuter, rOuter + nc + 1, 0);
  for (int q = 0; q < pOuter[n]; ++q)
  {
    ++rOuter[pInner[q] + 1];
  }
  std::partial_sum(rOuter, rOuter + nc + 1, rOuter);
  BigVector<int> fill(rOuter, rOuter + nc);
  for (int i = 0; i < n; ++i)
  {
    for (int q = pOuter[i]; q < pOuter[i + 1]; ++q)
    {
      const int k = fill[pInner[q]]++;
      rInner[k] = i;
      rValue[k] = std::conj(pValue[q]);
    }
  }
  return r;
}

/** Galerkin product R A P (R = P^H), row by row with a sparse accumulator. */
Matrix GalerkinProduct(const Matrix& r, const RowView& a, const Matrix& p)
{
  const int nc = static_cast<int>(r.rows());
  const int *rOuter = r.outerIndexPtr(), *rInner = r.innerIndexPtr();
  const int *pOuter = p.outerIndexPtr(), *pInner = p.innerIndexPtr();
  const Complex *rValue = r.valuePtr(), *pValue = p.valuePtr();
  // Symbolic pass: the exact number of entries per coarse row.
  BigVector<int> position(nc, -1);
  BigVector<int> counts(nc + 1, 0);
  for (int row = 0; row < nc; ++row)
  {
    int count = 0;
    for (int x = rOuter[row]; x < rOuter[row + 1]; ++x)
    {
      a.ForEach(rInner[x], [&](int, int j, const Complex&) {
        for (int z = pOuter[j]; z < pOuter[j + 1]; ++z)
        {
          if (position[pInner[z]] != row)
          {
            position[pInner[z]] = row;
            ++count;
          }
        }
      });
    }
    counts[row + 1] = counts[row] + count;
  }
  Matrix c(nc, nc);
  ResizeFreshEntries(c, counts[nc]);
  int* cOuter = c.outerIndexPtr();
  int* cInner = c.innerIndexPtr();
  Complex* cValue = c.valuePtr();
  std::fill(position.begin(), position.end(), -1);
  std::vector<std::pair<int, Complex>> scratch;
  int fill = 0;
  for (int row = 0; row < nc; ++row)
  {
    const int begin = fill;
    cOuter[row] = begin;
    for (int x = rOuter[row]; x < rOuter[row + 1]; ++x)
    {
      a.ForEach(rInner[x], [&](int, int j, const Complex& v) {
        const Complex ra = rValue[x] * v;
        for (int z = pOuter[j]; z < pOuter[j + 1]; ++z)
        {
          const int column = pInner[z];
          if (position[column] < begin)
          {
            position[column] = fill;
            cInner[fill] = column;
            cValue[fill++] = ra * pValue[z];
          }
          else
          {
            cValue[position[column]] += ra * pValue[z];
          }
        }
      });
    }
    SortRow(cInner, cValue, begin, fill, scratch);
  }
  cOuter[nc] = fill;
  return c;
}

// Rows 0 to rows - 1 of ForwardSweepWithResidual on rows sorted by column
// (lowerEnd: where each row's entries left of the diagonal end): the whole
// matrix's sweep, and the stored first half of a mirrored one.
inline void SweepSortedRows(int rows,
  const int* outer,
  const int* inner,
  const Complex* value,
  const BigVector<int>& lowerEnd,
  const Eigen::VectorXd& inverseDiagonal,
  const Vector& b,
  Complex* xs,
  Complex* rs)
{
  for (int i = 0; i < rows; ++i)
  {
    const int end = lowerEnd[i];
    Complex s = b[i];
    for (int p = outer[i]; p < end; ++p)
    {
      s -= value[p] * xs[inner[p]];
    }
    const Complex xi = s * inverseDiagonal[i];
    xs[i] = xi;
    rs[i] = 0.0;
    for (int p = outer[i]; p < end; ++p)
    {
      rs[inner[p]] -= std::conj(value[p]) * xi;
    }
  }
}

/**
 * Forward Gauss-Seidel sweep from x = 0, and the residual r = b - A x after it
 * in the same pass. After row i's update, b_i - sum_{j <= i} a_ij x_j = 0, so
 * r_i = -sum_{j > i} a_ij x_j = -sum_{j > i} conj(a_ji) x_j (A Hermitian): row j
 * adds its lower entries' share to r once x_j is known, and no second pass over
 * A is needed.
 */
void ForwardSweepWithResidual(const Matrix& a,
  const Eigen::VectorXd& inverseDiagonal,
  const BigVector<int>& lowerEnd,
  const Vector& b,
  Vector& x,
  Vector& r)
{
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const Complex* value = a.valuePtr();
  Complex* xs = x.data();
  Complex* rs = r.data();
  if (lowerEnd.empty())
  {
    for (int i = 0; i < n; ++i)
    {
      Complex s = b[i];
      for (int p = outer[i]; p < outer[i + 1]; ++p)
      {
        if (inner[p] < i)
        {
          s -= value[p] * xs[inner[p]];
        }
      }
      const Complex xi = s * inverseDiagonal[i];
      xs[i] = xi;
      rs[i] = 0.0;
      for (int p = outer[i]; p < outer[i + 1]; ++p)
      {
        if (inner[p] < i)
        {
          rs[inner[p]] -= std::conj(value[p]) * xi;
        }
      }
    }
    return;
  }
  // The same entries in the same order, without a test per entry.
  SweepSortedRows(n, outer, inner, value, lowerEnd, inverseDiagonal, b, xs, rs);
}

// Where each row's entries left of the diagonal end, or empty when a row is
// not sorted by column.
BigVector<int> LowerEnds(const Matrix& a)
{
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  BigVector<int> ends(n);
  for (int i = 0; i < n; ++i)
  {
    int end = outer[i];
    for (int p = outer[i]; p < outer[i + 1]; ++p)
    {
      if (p > outer[i] && inner[p] <= inner[p - 1])
      {
        return BigVector<int>();
      }
      end = inner[p] < i ? p + 1 : end;
    }
    ends[i] = end;
  }
  return ends;
}

// Backward Gauss-Seidel sweep (rows in decreasing order).
void BackwardSweep(
  const Matrix& a, const Eigen::VectorXd& inverseDiagonal, const Vector& b, Vector& x)
{
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const Complex* value = a.valuePtr();
  Complex* xs = x.data();
  for (int k = 0; k < n; ++k)
  {
    const int i = n - 1 - k;
    Complex s = b[i];
    for (int p = outer[i]; p < outer[i + 1]; ++p)
    {
      s -= value[p] * xs[inner[p]];
    }
    xs[i] += s * inverseDiagonal[i];
  }
}

/**
 * ForwardSweepWithResidual on a mirrored level (rows sorted): the lower
 * entries of row i + h are those of the stored row i from its Split on and
 * then those below its diagonal (LowerEnd), in this order, as in the whole
 * matrix's row.
 */
void ForwardSweepMirrored(const RowView& a,
  const Eigen::VectorXd& inverseDiagonal,
  const BigVector<int>& lowerEnd,
  const Vector& b,
  Vector& x,
  Vector& r)
{
  const int h = a.Half;
  const int* outer = a.Outer;
  const int* inner = a.Inner;
  const Complex* value = a.Value;
  const int* split = a.Split;
  Complex* xs = x.data();
  Complex* rs = r.data();
  SweepSortedRows(h, outer, inner, value, lowerEnd, inverseDiagonal, b, xs, rs);
  for (int k = 0; k < h; ++k)
  {
    const int i = k + h;
    Complex s = b[i];
    for (int p = split[k]; p < outer[k + 1]; ++p)
    {
      s -= std::conj(value[p]) * xs[inner[p] - h];
    }
    for (int p = outer[k]; p < lowerEnd[k]; ++p)
    {
      s -= std::conj(value[p]) * xs[inner[p] + h];
    }
    const Complex xi = s * inverseDiagonal[i];
    xs[i] = xi;
    rs[i] = 0.0;
    // The mirrored entry's conjugate is the stored value.
    for (int p = split[k]; p < outer[k + 1]; ++p)
    {
      rs[inner[p] - h] -= value[p] * xi;
    }
    for (int p = outer[k]; p < lowerEnd[k]; ++p)
    {
      rs[inner[p] + h] -= value[p] * xi;
    }
  }
}

// BackwardSweep on a mirrored level.
void BackwardSweepMirrored(const RowView& a,
  const Eigen::VectorXd& inverseDiagonal,
  const Vector& b,
  Vector& x)
{
  const int n = a.Size();
  Complex* xs = x.data();
  for (int k = 0; k < n; ++k)
  {
    const int i = n - 1 - k;
    Complex s = b[i];
    a.ForEach(i, [&](int, int j, const Complex& v) { s -= v * xs[j]; });
    xs[i] += s * inverseDiagonal[i];
  }
}

/** r = b - A x on a mirrored level, as Eigen forms it (r = b, then r += -1 times each row's sum).
 */
void ResidualMirrored(const RowView& rows, const Vector& b, const Vector& x, Vector& r)
{
  const int n = rows.Size();
  ResizeFreshDense(r, n);
  const Complex* xs = x.data();
  const Complex minusOne(-1.0);
  for (int i = 0; i < n; ++i)
  {
    Complex sum(0);
    rows.ForEach(i, [&](int, int j, const Complex& v) { sum += v * xs[j]; });
    Complex out = b[i];
    out += minusOne * sum;
    r[i] = out;
  }
}

// Per stored row of a mirrored level, its first entry with a column of h or more.
BigVector<int> Splits(const Matrix& top)
{
  const int h = static_cast<int>(top.rows());
  BigVector<int> split(h);
  for (int i = 0; i < h; ++i)
  {
    int p = top.outerIndexPtr()[i];
    while (p < top.outerIndexPtr()[i + 1] && top.innerIndexPtr()[p] < h)
    {
      ++p;
    }
    split[i] = p;
  }
  return split;
}
}

MultilevelSolver::MultilevelSolver() = default;
MultilevelSolver::~MultilevelSolver() = default;

int MultilevelSolver::LevelSize(int l) const
{
  const Level& level = *this->Levels[l];
  return static_cast<int>(level.A.rows()) * (level.Mirrored ? 2 : 1);
}

long long MultilevelSolver::LevelNonZeros(int l) const
{
  const Level& level = *this->Levels[l];
  return level.A.nonZeros() * (level.Mirrored ? 2 : 1);
}

long long MultilevelSolver::LevelStoredNonZeros(int l) const
{
  return this->Levels[l]->A.nonZeros();
}

bool MultilevelSolver::Setup(Matrix&& a, std::string& error)
{
  this->Levels.clear();
  if (a.rows() == 0 || a.rows() != a.cols())
  {
    error = "the system matrix is empty or not square";
    return false;
  }
  a.makeCompressed();
  auto level = std::make_unique<Level>();
  level->A.swap(a); // Eigen 3.4 sparse matrices have no move assignment
  return this->BuildLevels(std::move(level), error);
}

bool MultilevelSolver::SetupMirrored(Matrix&& top, std::string& error)
{
  this->Levels.clear();
  if (top.rows() == 0 || top.cols() != 2 * top.rows())
  {
    error = "the mirrored system matrix is empty or not h x 2h";
    return false;
  }
  top.makeCompressed();
  auto level = std::make_unique<Level>();
  level->A.swap(top);
  std::vector<std::pair<int, Complex>> scratch;
  if (LowerEnds(level->A).empty())
  {
    for (int i = 0; i < level->A.rows(); ++i)
    {
      SortRow(level->A.innerIndexPtr(),
        level->A.valuePtr(),
        level->A.outerIndexPtr()[i],
        level->A.outerIndexPtr()[i + 1],
        scratch);
    }
  }
  level->Mirrored = true;
  level->Split = Splits(level->A);
  if (this->Settings.SmoothProlongation || 2 * level->A.rows() <= this->Settings.CoarsestSize ||
      this->Settings.MaximumLevels <= 1 || LowerEnds(level->A).empty())
  {
    // Where the whole matrix is needed anyway (smoothing reads it whole, a
    // single level is factorised, a row repeats a column: the mirrored
    // sweeps need sorted rows): expand it.
    Matrix whole = Whole(RowView(level->A, level->Split));
    level->A.swap(whole);
    level->Mirrored = false;
    level->Split.clear();
  }
  return this->BuildLevels(std::move(level), error);
}

bool MultilevelSolver::BuildLevels(std::unique_ptr<Level> level, std::string& error)
{
  double threshold = this->Settings.StrengthThreshold;
  while (true)
  {
    const RowView rows = ViewOf(level->A, level->Mirrored, level->Split);
    const Eigen::VectorXd diagonal = DiagonalOf(rows);
    ResizeFreshDense(level->InverseDiagonal, diagonal.size());
    level->InverseDiagonal = diagonal.cwiseInverse();
    if (!level->InverseDiagonal.allFinite() || (diagonal.array() <= 0.0).any())
    {
      error = "the system matrix has a zero or negative diagonal entry";
      this->Levels.clear();
      return false;
    }
    const int n = rows.Size();
    const bool last = n <= this->Settings.CoarsestSize ||
      static_cast<int>(this->Levels.size()) + 1 >= this->Settings.MaximumLevels;
    BigVector<char> strong;
    BigVector<int> aggregate;
    BigVector<Complex> phase;
    if (!last)
    {
      strong = StrongEntries(rows, diagonal, threshold);
    }
    const int coarse = last ? n : Aggregate(rows, strong, aggregate, phase);
    if (last || coarse > 0.8 * n)
    {
      // Coarsest level (or coarsening stalled): factorise.
      if (level->Mirrored)
      {
        Matrix whole = Whole(rows);
        level->A.swap(whole);
        level->Mirrored = false;
        level->Split.clear();
      }
      this->Coarsest.compute(Eigen::SparseMatrix<Complex>(level->A));
      this->Levels.push_back(std::move(level));
      if (this->Coarsest.info() != Eigen::Success)
      {
        error = "the coarsest system could not be factorised (not positive definite)";
        this->Levels.clear();
        return false;
      }
      return true;
    }
    Matrix p = this->Settings.SmoothProlongation
      ? SmoothedProlongation(level->A, strong, aggregate, phase, coarse)
      : TentativeProlongation(aggregate, phase, coarse);
    level->P.swap(p);
    level->LowerEnd = LowerEnds(level->A);
    auto next = std::make_unique<Level>();
    // P^H as rows only for the Galerkin product: the V-cycle restricts with
    // P's adjoint directly, so the copy is not kept (less memory at the peak).
    Matrix c = GalerkinProduct(AdjointOf(level->P), rows, level->P);
    next->A.swap(c);
    ResizeFreshDense(level->Residual, n);
    ResizeFreshDense(level->CoarseRhs, coarse);
    ResizeFreshDense(level->CoarseX, coarse);
    this->Levels.push_back(std::move(level));
    level = std::move(next);
    // Coarse Galerkin matrices gather many weak entries; relax the threshold
    // as is usual for smoothed aggregation.
    threshold *= 0.5;
  }
}

void MultilevelSolver::VCycle(int l, const Vector& b, Vector& x)
{
  Level& level = *this->Levels[l];
  if (l + 1 == this->NumberOfLevels())
  {
    x = this->Coarsest.solve(b);
    return;
  }
  if (level.Mirrored)
  {
    ForwardSweepMirrored(
      RowView(level.A, level.Split), level.InverseDiagonal, level.LowerEnd, b, x, level.Residual);
  }
  else
  {
    ForwardSweepWithResidual(level.A, level.InverseDiagonal, level.LowerEnd, b, x, level.Residual);
  }
  level.CoarseRhs.noalias() = level.P.adjoint() * level.Residual;
  this->VCycle(l + 1, level.CoarseRhs, level.CoarseX);
  x.noalias() += level.P * level.CoarseX;
  if (level.Mirrored)
  {
    BackwardSweepMirrored(RowView(level.A, level.Split), level.InverseDiagonal, b, x);
  }
  else
  {
    BackwardSweep(level.A, level.InverseDiagonal, b, x);
  }
}

void MultilevelSolver::Multiply(int l, const Vector& x, Vector& y) const
{
  const Level& level = *this->Levels[l];
  if (level.Mirrored)
  {
    MultiplyMirrored(RowView(level.A, level.Split), x, y);
  }
  else
  {
    y.noalias() = level.A * x;
  }
}

void MultilevelSolver::Residual(int l, const Vector& b, const Vector& x, Vector& r) const
{
  const Level& level = *this->Levels[l];
  if (level.Mirrored)
  {
    ResidualMirrored(RowView(level.A, level.Split), b, x, r);
  }
  else
  {
    r.noalias() = b - level.A * x;
  }
}

void MultilevelSolver::Precondition(const Vector& r, Vector& z)
{
  ResizeFreshDense(z, r.size());
  this->VCycle(0, r, z);
}

Eigen::MatrixXcd MultilevelSolver::CoarseEigenvectors(const Eigen::VectorXd& mass, int count)
{
  const int levels = this->NumberOfLevels();
  if (levels < 2 || mass.size() != this->LevelSize(0))
  {
    return Eigen::MatrixXcd();
  }
  // Each vertex's mass goes to the coarse unknowns in proportion to |P_ij|.
  Eigen::VectorXd m = mass;
  for (int l = 0; l + 1 < levels; ++l)
  {
    const Matrix& p = this->Levels[l]->P;
    Eigen::VectorXd coarse = Eigen::VectorXd::Zero(p.cols());
    for (int i = 0; i < p.rows(); ++i)
    {
      double sum = 0.0;
      for (int q = p.outerIndexPtr()[i]; q < p.outerIndexPtr()[i + 1]; ++q)
      {
        sum += std::abs(p.valuePtr()[q]);
      }
      for (int q = p.outerIndexPtr()[i]; q < p.outerIndexPtr()[i + 1] && sum > 0.0; ++q)
      {
        coarse[p.innerIndexPtr()[q]] += m[i] * std::abs(p.valuePtr()[q]) / sum;
      }
    }
    m = std::move(coarse);
  }
  const int nc = static_cast<int>(m.size());
  count = std::max(1, std::min(count, nc));
  if (!((m.array() > 0.0).all()))
  {
    return Eigen::MatrixXcd();
  }
  // A deterministic rough start on the coarsest level (golden-ratio phases).
  Eigen::MatrixXcd start(nc, count);
  for (int j = 0; j < count; ++j)
  {
    for (int i = 0; i < nc; ++i)
    {
      const double t = std::fmod(0.6180339887498949 * (i + 1) * (j + 1) + 0.1 * j, 1.0);
      start(i, j) = std::polar(1.0, 6.283185307179586 * t);
    }
  }
  EigenOptions options;
  options.Tolerance = 1e-4;
  options.MaximumIterations = 50;
  Vector x;
  EigenResult result;
  std::string error;
  Eigen::MatrixXcd block;
  const auto precondition = [this](const Vector& r, Vector& z) { z = this->Coarsest.solve(r); };
  if (!SmallestEigenvector(
        this->Levels[levels - 1]->A, m, precondition, start, options, x, result, error, &block))
  {
    return Eigen::MatrixXcd();
  }
  for (int l = levels - 2; l >= 0; --l)
  {
    block = (this->Levels[l]->P * block).eval();
  }
  return block;
}

void MultilevelSolver::CoarseStart(const Vector& b, Vector& x)
{
  // Full multigrid: restrict b to every level, solve the coarsest, then
  // prolong and correct with one V-cycle per level.
  const int levels = this->NumberOfLevels();
  std::vector<Vector> rhs(levels);
  rhs[0] = b;
  for (int l = 0; l + 1 < levels; ++l)
  {
    rhs[l + 1] = this->Levels[l]->P.adjoint() * rhs[l];
  }
  Vector current = this->Coarsest.solve(rhs[levels - 1]);
  for (int l = levels - 2; l >= 0; --l)
  {
    Level& level = *this->Levels[l];
    Vector fine = level.P * current;
    Vector residual;
    this->Residual(l, rhs[l], fine, residual);
    Vector correction(fine.size());
    this->VCycle(l, residual, correction);
    current = fine + correction;
  }
  x = std::move(current);
}

// Long by design: preconditioned conjugate gradients, whose recurrences
// share every work vector (kept between solves) with the start and the checks.
bool MultilevelSolver::Solve(const Vector& b, Vector& x, Start start, std::string& error)
{
  this->LastIterations = 0;
  this->LastResidual = 0.0;
  this->LastConverged = false;
  if (this->Levels.empty() || b.size() != this->LevelSize(0))
  {
    error = "the solver has no hierarchy for a system of this size";
    return false;
  }
  const int n = static_cast<int>(b.size());
  if (start == Start::Coarse)
  {
    this->CoarseStart(b, x);
  }
  const bool zero = start != Start::Coarse && (start == Start::Zero || x.size() != n);
  if (zero)
  {
    ResizeFreshDense(x, n);
    x.setZero();
  }
  const double bNorm = b.norm();
  if (bNorm == 0.0)
  {
    x.setZero();
    this->LastConverged = true;
    return true;
  }
  // The work vectors persist between solves: repeated solves with one
  // hierarchy (inverse iteration) then touch no fresh memory.
  // A p and the preconditioned residual z share one vector: A p is dead once
  // r is updated, before the V-cycle writes z (one fine-level vector less).
  Vector& r = this->WorkResidual;
  Vector& z = this->WorkPreconditioned;
  Vector& p = this->WorkDirection;
  Vector& ap = z;
  ResizeFreshDense(r, n);
  ResizeFreshDense(z, n);
  ResizeFreshDense(p, n);
  if (zero)
  {
    r = b;
  }
  else
  {
    this->Residual(0, b, x, r);
  }
  this->LastResidual = r.norm() / bNorm;
  if (this->LastResidual <= this->Settings.Tolerance)
  {
    this->LastConverged = true;
    return true;
  }
  this->VCycle(0, r, z);
  p = z;
  double rz = r.dot(z).real();
  for (int it = 1; it <= this->Settings.MaximumIterations; ++it)
  {
    this->Multiply(0, p, ap);
    const double pap = p.dot(ap).real();
    if (!(pap > 0.0) || !(rz > 0.0))
    {
      error = "conjugate gradients broke down: the system is not positive definite";
      return false;
    }
    const double alpha = rz / pap;
    x += alpha * p;
    r -= alpha * ap;
    this->LastIterations = it;
    this->LastResidual = r.norm() / bNorm;
    if (this->Monitor)
    {
      this->Monitor(it, this->LastResidual);
    }
    if (this->LastResidual <= this->Settings.Tolerance)
    {
      this->LastConverged = true;
      return true;
    }
    if (it == this->Settings.MaximumIterations)
    {
      break; // a last V-cycle would only serve a next direction
    }
    this->VCycle(0, r, z);
    const double rzNext = r.dot(z).real();
    p = z + (rzNext / rz) * p;
    rz = rzNext;
  }
  return true;
}

namespace {
using Dense = Eigen::MatrixXcd;

/**
 * Rayleigh-Ritz on the span of the columns of s (as = A' s): the
 * coefficients c (columns x k) of the k lowest Ritz vectors s c, orthonormal,
 * and their values. Directions of the Gram matrix below 1e-10 of its largest
 * eigenvalue are dropped; false when fewer than k remain.
 */
bool RayleighRitz(const Dense& s, const Dense& as, int k, Dense& c, Eigen::VectorXd& values)
{
  const int m = static_cast<int>(s.cols());
  Dense lower = Dense::Zero(m, m);
  lower.selfadjointView<Eigen::Lower>().rankUpdate(s.adjoint());
  const Dense gram = lower.selfadjointView<Eigen::Lower>();
  Dense energy = s.adjoint() * as;
  energy = 0.5 * (energy + energy.adjoint()).eval();
  Eigen::SelfAdjointEigenSolver<Dense> basis(gram);
  if (basis.info() != Eigen::Success || !basis.eigenvalues().allFinite())
  {
    return false;
  }
  const double largest = basis.eigenvalues().maxCoeff();
  int kept = 0;
  for (int j = 0; j < m; ++j)
  {
    kept += basis.eigenvalues()[j] > 1e-10 * largest ? 1 : 0;
  }
  if (kept < k || !(largest > 0.0))
  {
    return false;
  }
  // Eigenvalues ascend: the kept directions are the last ones.
  const Dense q =
    basis.eigenvectors().rightCols(kept) *
    basis.eigenvalues().tail(kept).cwiseSqrt().cwiseInverse().cast<Complex>().asDiagonal();
  const Dense reduced = q.adjoint() * energy * q;
  Eigen::SelfAdjointEigenSolver<Dense> ritz(0.5 * (reduced + reduced.adjoint()));
  if (ritz.info() != Eigen::Success || !ritz.eigenvalues().allFinite())
  {
    return false;
  }
  c = q * ritz.eigenvectors().leftCols(k);
  values = ritz.eigenvalues().head(k);
  return true;
}
}

// Long by design: one block iteration in the mass-scaled space (the start,
// preconditioned steps, Rayleigh-Ritz, the convergence test) whose blocks and
// projections flow through every step.
bool SmallestEigenvector(const MultilevelSolver::Matrix& a,
  const Eigen::VectorXd& mass,
  const std::function<void(const MultilevelSolver::Vector&, MultilevelSolver::Vector&)>&
    precondition,
  const Eigen::MatrixXcd& start,
  const EigenOptions& options,
  MultilevelSolver::Vector& x,
  EigenResult& result,
  std::string& error,
  Eigen::MatrixXcd* block)
{
  result = EigenResult();
  const int n = static_cast<int>(a.rows());
  const int k = static_cast<int>(start.cols());
  if (n == 0 || a.cols() != n || mass.size() != n || start.rows() != n || k < 1 || k > n)
  {
    error = "the eigenproblem's matrix, masses and start block do not fit";
    return false;
  }
  // y = M^1/2 x: A' = M^-1/2 A M^-1/2 and T' = M^1/2 T M^1/2.
  const Eigen::VectorXd root = mass.cwiseSqrt();
  const Eigen::VectorXd inverseRoot = root.cwiseInverse();
  Vector in(n), out(n);
  auto applyA = [&](const Dense& y, Dense& ay) {
    ay.resize(n, y.cols());
    for (int j = 0; j < y.cols(); ++j)
    {
      in = inverseRoot.cwiseProduct(y.col(j));
      out.noalias() = a * in;
      ay.col(j) = inverseRoot.cwiseProduct(out);
    }
  };
  auto applyT = [&](const Dense& r, Dense& w) {
    w.resize(n, r.cols());
    for (int j = 0; j < r.cols(); ++j)
    {
      in = root.cwiseProduct(r.col(j));
      precondition(in, out);
      w.col(j) = root.cwiseProduct(out);
      ++result.Preconditionings;
    }
  };
  auto normalise = [](Dense& v, Dense& av) {
    for (int j = 0; j < v.cols(); ++j)
    {
      const double norm = v.col(j).norm();
      if (norm > 0.0)
      {
        v.col(j) /= norm;
        av.col(j) /= norm;
      }
    }
  };
  const char* collapse = "the smallest-eigenvector iteration broke down (the system is not "
                         "positive semi-definite, or not finite)";

  // The first block: the start, preconditioned (one step of inverse iteration).
  Dense y, ay;
  Dense startY = root.cast<Complex>().asDiagonal() * start;
  applyT(startY, y);
  startY.resize(0, 0);
  applyA(y, ay);
  normalise(y, ay);
  Dense c;
  Eigen::VectorXd mu;
  if (!RayleighRitz(y, ay, k, c, mu))
  {
    error = collapse;
    return false;
  }
  y = y * c;
  ay = ay * c;
  Dense p, ap, w, aw, s, as;
  const double scale = options.Shift;
  for (int it = 0;; ++it)
  {
    Dense r = ay - y * mu.cast<Complex>().asDiagonal();
    result.Value = mu[0];
    result.Residual = r.col(0).norm() / (std::abs(mu[0]) + scale);
    result.Iterations = it;
    if (!std::isfinite(result.Residual))
    {
      error = collapse;
      return false;
    }
    if (options.Monitor && it > 0)
    {
      options.Monitor(it, result.Residual);
    }
    if (result.Residual <= options.Tolerance)
    {
      result.Converged = true;
      break;
    }
    if (it == options.MaximumIterations)
    {
      break;
    }
    applyT(r, w);
    r.resize(0, 0);
    applyA(w, aw);
    normalise(w, aw);
    const int blocks = p.cols() > 0 ? 3 : 2;
    s.resize(n, blocks * k);
    as.resize(n, blocks * k);
    s.leftCols(k) = y;
    s.middleCols(k, k) = w;
    as.leftCols(k) = ay;
    as.middleCols(k, k) = aw;
    if (blocks == 3)
    {
      normalise(p, ap);
      s.rightCols(k) = p;
      as.rightCols(k) = ap;
    }
    if (!RayleighRitz(s, as, k, c, mu))
    {
      if (blocks == 3)
      {
        // The directions became dependent: restart without them.
        p.resize(0, 0);
        ap.resize(0, 0);
        continue;
      }
      error = collapse;
      return false;
    }
    const int rest = static_cast<int>(s.cols()) - k;
    p.noalias() = s.rightCols(rest) * c.bottomRows(rest);
    ap.noalias() = as.rightCols(rest) * c.bottomRows(rest);
    y.noalias() = s.leftCols(k) * c.topRows(k);
    ay.noalias() = as.leftCols(k) * c.topRows(k);
    y += p;
    ay += ap;
  }
  // The wanted vector, back in x = M^-1/2 y, with ||x||_M = 1.
  x = inverseRoot.cwiseProduct(y.col(0) / y.col(0).norm());
  if (block)
  {
    *block = inverseRoot.cast<Complex>().asDiagonal() * y;
  }
  return true;
}

} // namespace rap
