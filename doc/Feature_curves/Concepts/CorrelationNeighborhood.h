// Documentation only: the concept of the neighbourhood policies of phase 2.

/*!
\ingroup PkgFeatureCurvesConcepts
\cgalConcept

A policy of phase 2 (`CGAL::Feature_curves::filter_feature_candidates()`, and
`CGAL::Feature_curves::detect_feature_curves()` through the named parameter
`neighborhood_policy`): it decides which candidates around candidate `i` make
its neighbourhood, and measures how well they lie along a line.  Phase 2 keeps
candidate `i` when the value is at least `correlation_threshold()` of the
candidate set.

The policy sees only the candidates of `i`'s own type (ridges and valleys are
filtered apart), through a `CGAL::Feature_curves::Candidate_set`, which also
carries the lengths of the phase: `correlation_radius()` (delta),
`ellipsoid_ratio()` (c) and `neighbor_radius()` (omega).  The usual way to
measure is to add the chosen points to a
`CGAL::Feature_curves::Linearity_accumulator` and return its `linearity()`,
returning 0 when fewer than `CandidateSet::minimum_neighborhood_size` points
were chosen.

Requirements:
- copy constructible: the named parameter stores a copy;
- `linearity()` is `const` and may be called from several threads at once
  under `CGAL::Parallel_tag`: a model keeps no mutable state, or keeps it per
  thread (`CGAL::Feature_curves::Growing_sphere_neighborhood` sorts in a
  `thread_local` buffer);
- the value is in [0, 1], 1 for points on a line, 0 for an isotropic spread
  or a neighbourhood too small to say.

\cgalHasModel `CGAL::Feature_curves::Oriented_ellipsoid_neighborhood` (the default; the thesis' "PCA heuristic")
\cgalHasModel `CGAL::Feature_curves::Growing_sphere_neighborhood` (Pang & Pang's growing sphere)

\sa \ref FeatureCurvesMethod "the method", phase 2.
*/
class CorrelationNeighborhood
{
public:
  /*!
    returns the linearity, in [0, 1], of the neighbourhood of candidate `i`
    among `candidates`.

    \tparam CandidateSet a `CGAL::Feature_curves::Candidate_set<GeomTraits>`
    \param i the index of the candidate, an index of the input points; `i` is a
      member of `candidates`
    \param candidates the candidates of `i`'s type, with the parameters of phase 2
  */
  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const;
};
