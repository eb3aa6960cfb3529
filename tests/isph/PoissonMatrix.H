#pragma once
// The pressure solvers' test system: a 2D five-point Laplacian on n x n points with the
// Dirichlet rows removed (SPD, an M-matrix like the SPH pressure matrix).

#include "pressureSolvers/PressureSolver.H"

#include <vector>

namespace sphdem::test
{

inline SparseMatrix laplacian(int n)
{
    std::vector<Eigen::Triplet<double>> t;
    const auto id = [n](int i, int j) { return i * n + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            t.emplace_back(id(i, j), id(i, j), 4.0);
            if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
            if (i + 1 < n) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
            if (j + 1 < n) t.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    SparseMatrix A(n * n, n * n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

}  // namespace sphdem::test
