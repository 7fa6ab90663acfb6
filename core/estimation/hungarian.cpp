#include "estimation/hungarian.h"

#include <limits>

namespace tandem {

std::vector<int> hungarianAssignment(const Eigen::MatrixXd& cost)
{
    const int rows = int(cost.rows());
    const int cols = int(cost.cols());
    std::vector<int> result(size_t(rows), -1);
    if (rows == 0 || cols == 0) {
        return result;
    }
    // The method wants no more rows than columns: solve the transpose otherwise.
    const bool transposed = rows > cols;
    const Eigen::MatrixXd a = transposed ? Eigen::MatrixXd(cost.transpose()) : cost;
    const int n = int(a.rows());
    const int m = int(a.cols());
    const double inf = std::numeric_limits<double>::infinity();
    // 1-based potentials u (rows), v (columns); p[j] the row on column j, way[j] the path.
    std::vector<double> u(size_t(n + 1), 0.0), v(size_t(m + 1), 0.0);
    std::vector<int> p(size_t(m + 1), 0), way(size_t(m + 1), 0);
    for (int i = 1; i <= n; ++i) {
        p[0] = i;
        int j0 = 0;
        std::vector<double> minv(size_t(m + 1), inf);
        std::vector<bool> used(size_t(m + 1), false);
        // Grow the alternating tree from row i until it reaches a free column.
        do {
            used[size_t(j0)] = true;
            const int i0 = p[size_t(j0)];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= m; ++j) {
                if (used[size_t(j)]) {
                    continue;
                }
                const double reduced = a(i0 - 1, j - 1) - u[size_t(i0)] - v[size_t(j)];
                if (reduced < minv[size_t(j)]) {
                    minv[size_t(j)] = reduced;
                    way[size_t(j)] = j0;
                }
                if (minv[size_t(j)] < delta) {
                    delta = minv[size_t(j)];
                    j1 = j;
                }
            }
            for (int j = 0; j <= m; ++j) {
                if (used[size_t(j)]) {
                    u[size_t(p[size_t(j)])] += delta;
                    v[size_t(j)] -= delta;
                } else {
                    minv[size_t(j)] -= delta;
                }
            }
            j0 = j1;
        } while (p[size_t(j0)] != 0);
        // Flip the path's assignments.
        do {
            const int j1 = way[size_t(j0)];
            p[size_t(j0)] = p[size_t(j1)];
            j0 = j1;
        } while (j0 != 0);
    }
    for (int j = 1; j <= m; ++j) {
        if (p[size_t(j)] == 0) {
            continue;
        }
        const int row = p[size_t(j)] - 1;
        const int col = j - 1;
        if (transposed) {
            result[size_t(col)] = row;
        } else {
            result[size_t(row)] = col;
        }
    }
    return result;
}

} // namespace tandem
