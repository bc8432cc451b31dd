// Documentation only: the concept of the neighbour searches of phase 1.

/*!
\ingroup PkgFeatureCurvesConcepts
\cgalConcept

The exact k-nearest-neighbour search of phase 1
(`CGAL::Feature_curves::compute_principal_curvatures()`,
`CGAL::Feature_curves::resolve_detection_parameters()` and
`CGAL::Feature_curves::detect_feature_curves()`, through the named parameter
`neighbor_search`).  Phase 1 builds one tree over the distinct points and asks
it for the k nearest points of each: the rows of the neighbour graph from
which the average spacing, the noise and the jets are computed and along which
the normals are oriented.

**Tie rule.**  A row is the first `min(k, n)` points of the order by squared
distance to the query point, then by index: of two points at the same
distance the one of smaller index comes first, and of points tied at the k-th
distance those of smallest index are kept.  The squared distance is that of
the kernel, `(x - qx)^2 + (y - qy)^2 + (z - qz)^2` summed in that order, in
`double` for a kernel of `double` coordinates.  Every model obeys the rule, so
that all give the same rows, and the detection gives the same curves with
each.

Requirements:
- copy constructible: the named parameter stores a copy;
- `build()` is `const`; the tree it returns is queried from several threads
  at once under `CGAL::Parallel_tag`, so `Tree::nearest()` keeps no mutable
  state but per thread.

\cgalHasModel `CGAL::Feature_curves::Point_kd_tree_search` (the default)
\cgalHasModel `CGAL::Feature_curves::Orthogonal_neighbor_search` (CGAL's `Orthogonal_k_neighbor_search`)

\sa `JetFitter`, \ref FeatureCurvesMethod "the method", phase 1.
*/
class NeighborSearch
{
public:
  /*!
    The search structure over one point set: any type with the two members below.
  */
  class Tree
  {
  public:
    /*!
      writes to `row` the indices of the `min(k, n)` nearest points of
      `points[i]` (itself included), in the order of the tie rule.
    */
    void nearest(std::size_t i, std::size_t k, std::vector<std::uint32_t>& row) const;

    /*!
      a permutation of the indices 0 to n - 1, as a range of `std::uint32_t`:
      the order in which phase 1 queries the points (nearby queries one after
      the other, for the cache).  It does not change the rows.
    */
    const unspecified_type& order() const;
  };

  /*!
    builds the tree over `points`, which outlive it; in parallel with
    `ConcurrencyTag` = `CGAL::Parallel_tag` when the model can, into a tree
    that gives the same rows.
  */
  template <class ConcurrencyTag, class Point_3>
  Tree build(const std::vector<Point_3>& points) const;
};
