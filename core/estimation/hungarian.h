#pragma once

#include <vector>

#include <Eigen/Core>

namespace tandem {

/**
 * @brief The assignment of least total cost (Kuhn's Hungarian method, in the O(n³) form with
 *        row and column potentials of Jonker and Volgenant's shortest augmenting paths).
 *
 * Rows are assigned to columns, each to at most one; a rectangular matrix leaves
 * |rows - cols| of the larger side unassigned. Costs must be finite.
 *
 * @param cost rows × cols
 * @return for every row the column it is assigned to, -1 for none
 */
std::vector<int> hungarianAssignment(const Eigen::MatrixXd& cost);

} // namespace tandem
