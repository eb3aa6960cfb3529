#pragma once
// Fixed-size vectors over the compile-time dimension. Eigen's fixed types keep 2D runs at two
// components, with no frozen third one.

#include <Eigen/Core>

#include <cstdint>

namespace sphdem
{

using scalar = double;
using label = std::int64_t;

template<int Dim>
using Vector = Eigen::Matrix<scalar, Dim, 1>;

template<int Dim>
using Tensor = Eigen::Matrix<scalar, Dim, Dim>;

using Vector2 = Vector<2>;
using Vector3 = Vector<3>;

}  // namespace sphdem
