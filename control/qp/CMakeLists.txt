# strider_qp: dense convex QP (DenseQp) and the lexicographic task hierarchy (HierarchicalQp).
add_library(strider_qp STATIC
  pivoted_qr.cc
  dual_active_set.cc
  dense_qp.cc
  hierarchical_qp.cc
)
target_include_directories(strider_qp PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_qp PUBLIC Eigen3::Eigen PRIVATE strider_warnings)
