/**
 * @file    rapUnionFind.h
 * @brief   Disjoint sets (union-find with path halving) and the modulo that
 *          stays non-negative: small tools the graph algorithms share.
 */
#ifndef rapUnionFind_h
#define rapUnionFind_h

#include <algorithm>
#include <numeric>
#include <vector>

namespace rap
{

/** a mod n in [0, n) for any sign of a. */
inline int Mod(int a, int n)
{
  return ((a % n) + n) % n;
}

struct UnionFind
{
  std::vector<int> Parent;
  explicit UnionFind(int n = 0)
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
  /** Join the sets of a and b; the smaller root stays the root, which is returned. */
  int Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
    return std::min(a, b);
  }
};

} // namespace rap

#endif
