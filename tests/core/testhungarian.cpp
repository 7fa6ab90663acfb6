#include <algorithm>
#include <numeric>
#include <random>

#include <QTest>

#include "estimation/hungarian.h"

using namespace tandem;

namespace {

double totalCost(const Eigen::MatrixXd& cost, const std::vector<int>& assignment)
{
    double sum = 0;
    for (size_t i = 0; i < assignment.size(); ++i) {
        if (assignment[i] >= 0) {
            sum += cost(Eigen::Index(i), assignment[i]);
        }
    }
    return sum;
}

/** The least cost over every assignment of min(rows, cols) pairs, by enumeration. */
double bruteForce(const Eigen::MatrixXd& cost)
{
    const bool transposed = cost.rows() > cost.cols();
    const Eigen::MatrixXd a = transposed ? Eigen::MatrixXd(cost.transpose()) : cost;
    std::vector<int> columns(size_t(a.cols()));
    std::iota(columns.begin(), columns.end(), 0);
    double best = 1e300;
    do {
        double sum = 0;
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            sum += a(i, columns[size_t(i)]);
        }
        best = std::min(best, sum);
    } while (std::next_permutation(columns.begin(), columns.end()));
    return best;
}

} // namespace

class TestHungarian : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void knownSquare()
    {
        // The classic example: the greedy pick of the smallest (1 at (0,1)) is not optimal.
        Eigen::MatrixXd cost(3, 3);
        cost << 4, 1, 3, 2, 0, 5, 3, 2, 2;
        const std::vector<int> a = hungarianAssignment(cost);
        QCOMPARE(a, (std::vector<int>{1, 0, 2}));
        QCOMPARE(totalCost(cost, a), 5.0);
    }

    void rectangularLeavesTheSurplusOut()
    {
        Eigen::MatrixXd wide(2, 4);
        wide << 9, 9, 1, 9, 9, 9, 9, 2;
        QCOMPARE(hungarianAssignment(wide), (std::vector<int>{2, 3}));
        Eigen::MatrixXd tall(4, 2);
        tall << 9, 9, 1, 9, 9, 9, 9, 2;
        QCOMPARE(hungarianAssignment(tall), (std::vector<int>{-1, 0, -1, 1}));
        QCOMPARE(hungarianAssignment(Eigen::MatrixXd(0, 3)), std::vector<int>{});
        QCOMPARE(hungarianAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
    }

    void optimalOnRandomMatrices()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int trial = 0; trial < 200; ++trial) {
            const int rows = 1 + int(rng() % 5);
            const int cols = 1 + int(rng() % 5);
            Eigen::MatrixXd cost(rows, cols);
            for (int i = 0; i < rows; ++i) {
                for (int j = 0; j < cols; ++j) {
                    // Some ties, as IoU costs of 1 (no overlap) have.
                    cost(i, j) = u(rng) < 0.3 ? 1.0 : u(rng);
                }
            }
            const std::vector<int> a = hungarianAssignment(cost);
            QCOMPARE(int(a.size()), rows);
            std::vector<int> used;
            for (int c : a) {
                if (c >= 0) {
                    QVERIFY(c < cols);
                    used.push_back(c);
                }
            }
            QCOMPARE(int(used.size()), std::min(rows, cols));
            std::sort(used.begin(), used.end());
            QVERIFY(std::adjacent_find(used.begin(), used.end()) == used.end());
            QVERIFY2(std::abs(totalCost(cost, a) - bruteForce(cost)) < 1e-9,
                qPrintable(QStringLiteral("trial %1").arg(trial)));
        }
    }
};

QTEST_APPLESS_MAIN(TestHungarian)
#include "testhungarian.moc"
