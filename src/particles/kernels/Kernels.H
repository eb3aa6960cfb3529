#pragma once
// SPH smoothing kernels W(r, h) and their radial derivatives in 2D and 3D. Each kernel is a small
// value type with inline functions; a run-time name selects the type once and a template
// dispatch (withKernel) runs the particle loops on the concrete type: no virtual call per pair.

#include "primitives/Vector.H"

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace sphdem
{

class Dictionary;

namespace kernelDetail
{
constexpr double pi = 3.14159265358979323846;
}

// A kernel of compact support: W(r) = sigma w(q) and dW/dr = (sigma / h) w'(q), q = r / h, sigma
// the shape's normalisation in Dim dimensions over h^Dim. A shape states its name, support ratio
// and normalisations (info), and W, dW/dr from sigma and q (zero beyond the support).
// What a shape states of itself, in one line (Shape::info).
struct KernelShapeInfo
{
    const char* typeName;
    double supportRatio;  // support radius / h
    double sigma2D, sigma3D;  // normalisation times h^Dim
};

template<int Dim, class Shape>
struct RadialKernel
{
    static constexpr const char* typeName = Shape::info.typeName;
    static constexpr double supportRatio = Shape::info.supportRatio;
    explicit RadialKernel(double h) : h(h), invH(1 / h), sigma((Dim == 2 ? Shape::info.sigma2D : Shape::info.sigma3D) / std::pow(h, Dim)) {}
    double W(double r) const { return Shape::W(sigma, r * invH); }
    double dWdr(double r) const { return Shape::dWdr(sigma, invH, r * invH); }
    double h, invH, sigma;
};

namespace kernelShapes
{

// Monaghan's cubic B-spline, support 2h.
struct CubicSpline
{
    static constexpr KernelShapeInfo info{"cubicSpline", 2, 10.0 / (7 * kernelDetail::pi), 1.0 / kernelDetail::pi};
    static double W(double sigma, double q)
    {
        if (q < 1) return sigma * (1 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2) return sigma * 0.25 * (2 - q) * (2 - q) * (2 - q);
        return 0;
    }
    static double dWdr(double sigma, double invH, double q)
    {
        if (q < 1) return sigma * invH * (-3 * q + 2.25 * q * q);
        if (q < 2) return -sigma * invH * 0.75 * (2 - q) * (2 - q);
        return 0;
    }
};

// Morris' quintic spline, support 3h.
struct QuinticSpline
{
    static constexpr KernelShapeInfo info{"quinticSpline", 3, 7.0 / (478 * kernelDetail::pi), 1.0 / (120 * kernelDetail::pi)};
    static double W(double sigma, double q)
    {
        if (q >= 3) return 0;
        const double a = 3 - q, b = 2 - q, c = 1 - q;
        double w = a * a * a * a * a;
        if (q < 2) w -= 6 * b * b * b * b * b;
        if (q < 1) w += 15 * c * c * c * c * c;
        return sigma * w;
    }
    static double dWdr(double sigma, double invH, double q)
    {
        if (q >= 3) return 0;
        const double a = 3 - q, b = 2 - q, c = 1 - q;
        double d = -5 * a * a * a * a;
        if (q < 2) d += 30 * b * b * b * b;
        if (q < 1) d -= 75 * c * c * c * c;
        return sigma * invH * d;
    }
};

// Wendland C2, support 2h: w = (1 - q/2)^4 (2q + 1).
struct WendlandC2
{
    static constexpr KernelShapeInfo info{"WendlandC2", 2, 7.0 / (4 * kernelDetail::pi), 21.0 / (16 * kernelDetail::pi)};
    static double W(double sigma, double q)
    {
        const double a = 1 - 0.5 * q;
        return q >= 2 ? 0 : sigma * a * a * a * a * (2 * q + 1);
    }
    static double dWdr(double sigma, double invH, double q)
    {
        const double a = 1 - 0.5 * q;
        return q >= 2 ? 0 : -sigma * invH * 5 * q * a * a * a;
    }
};

// Wendland C4, support 2h: w = (1 - q/2)^6 (35q^2/12 + 3q + 1).
struct WendlandC4
{
    static constexpr KernelShapeInfo info{"WendlandC4", 2, 9.0 / (4 * kernelDetail::pi), 495.0 / (256 * kernelDetail::pi)};
    static double W(double sigma, double q)
    {
        if (q >= 2) return 0;
        const double a2 = (1 - 0.5 * q) * (1 - 0.5 * q);
        return sigma * a2 * a2 * a2 * (35.0 / 12 * q * q + 3 * q + 1);
    }
    static double dWdr(double sigma, double invH, double q)
    {
        if (q >= 2) return 0;
        const double a = 1 - 0.5 * q, a5 = a * a * a * a * a;
        const double p = 35.0 / 12 * q * q + 3 * q + 1, dp = 35.0 / 6 * q + 3;
        return sigma * invH * a5 * (-3 * p + a * dp);
    }
};

}  // namespace kernelShapes

template<int Dim> using CubicSpline = RadialKernel<Dim, kernelShapes::CubicSpline>;
template<int Dim> using QuinticSpline = RadialKernel<Dim, kernelShapes::QuinticSpline>;
template<int Dim> using WendlandC2 = RadialKernel<Dim, kernelShapes::WendlandC2>;
template<int Dim> using WendlandC4 = RadialKernel<Dim, kernelShapes::WendlandC4>;

// grad_i W(|r_ij|) for r_ij = x_i - x_j.
template<class Kernel, int Dim>
inline Vector<Dim> gradW(const Kernel& kernel, const Vector<Dim>& rij, double r)
{
    return r > 0 ? Vector<Dim>(kernel.dWdr(r) / r * rij) : Vector<Dim>::Zero();
}

// The kernels, in the order their names are listed: the one table that the names (kernelNames),
// the selection (readKernelType) and the dispatch (withKernel) are all read from. A new kernel is
// a struct above, an entry here and its KernelType (the position in this list).
template<int Dim>
using KernelList = std::tuple<CubicSpline<Dim>, QuinticSpline<Dim>, WendlandC2<Dim>, WendlandC4<Dim>>;

enum class KernelType { cubicSpline, quinticSpline, WendlandC2, WendlandC4 };

// Valid names, for messages and -help.
const std::vector<std::string>& kernelNames();
// Reads a kernel name from `dict.key`; an unknown name lists the valid ones.
KernelType readKernelType(const Dictionary& dict, const std::string& key);
double supportRatio(KernelType type);

// Calls f(kernel) with the concrete kernel type selected at run time: KernelList's entry I.
template<int Dim, std::size_t I = 0, class F>
decltype(auto) withKernel(KernelType type, double h, F&& f)
{
    using Kernel = std::tuple_element_t<I, KernelList<Dim>>;
    if constexpr (I + 1 < std::tuple_size_v<KernelList<Dim>>)
    {
        if (std::size_t(type) != I) return withKernel<Dim, I + 1>(type, h, std::forward<F>(f));
    }
    return f(Kernel(h));
}

}  // namespace sphdem
