// SPDX-License-Identifier: GPL-3.0-or-later
// Disjoint sets of {0, ..., n - 1}, for the clusters of joined ends.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_UNION_FIND_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_UNION_FIND_H

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// Union-find with path compression and union by size.  Each set also keeps
// its members, in the order unions brought them in, and a leader: the
// leader of the set named first in unite() leads the union, whichever tree
// root is kept, so that what the sets are and how they are listed does not
// depend on the shape of the trees.
class Union_find
{
public:
  explicit Union_find(std::size_t n) : m_parent(n), m_size(n, 1), m_leader(n), m_members(n)
  {
    std::iota(m_parent.begin(), m_parent.end(), std::size_t(0));
    std::iota(m_leader.begin(), m_leader.end(), std::size_t(0));
    for (std::size_t i = 0; i < n; ++i) m_members[i] = {i};
  }

  // The number of elements.
  std::size_t size() const { return m_parent.size(); }

  // The root of the tree of `i` (which element it is depends on the unions
  // made; see leader() for one that does not).
  std::size_t find(std::size_t i)
  {
    std::size_t root = i;
    while (m_parent[root] != root) root = m_parent[root];
    while (m_parent[i] != root) i = std::exchange(m_parent[i], root);
    return root;
  }

  bool same_set(std::size_t i, std::size_t j) { return find(i) == find(j); }

  // The leader of the set of `i`.
  std::size_t leader(std::size_t i) { return m_leader[find(i)]; }

  // The members of the set of `i`.
  const std::vector<std::size_t>& members(std::size_t i) { return m_members[find(i)]; }

  // Joins the sets of `a` and `b`: the members of the set of `a`, then those
  // of the set of `b`, under the leader of `a`.  Returns false, changing
  // nothing, when they are one set already.
  bool unite(std::size_t a, std::size_t b)
  {
    std::size_t ra = find(a), rb = find(b);
    if (ra == rb) return false;
    std::vector<std::size_t> members = std::move(m_members[ra]);
    members.insert(members.end(), m_members[rb].begin(), m_members[rb].end());
    m_members[ra].clear();
    m_members[rb].clear();
    const std::size_t leader = m_leader[ra];
    if (m_size[ra] < m_size[rb]) std::swap(ra, rb);
    m_parent[rb] = ra;
    m_size[ra] += m_size[rb];
    m_leader[ra] = leader;
    m_members[ra] = std::move(members);
    return true;
  }

private:
  std::vector<std::size_t> m_parent, m_size, m_leader;
  std::vector<std::vector<std::size_t>> m_members;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_UNION_FIND_H
