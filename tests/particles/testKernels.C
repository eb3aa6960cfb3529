// Kernel normalisation, derivative consistency and lattice moments for every kernel in 2D and 3D.

#include "kernels/Kernels.H"
#include "kernels/LatticeSums.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

#include <gtest/gtest.h>

using namespace sphdem;

namespace
{

template<class Kernel>
void checkKernel(int dim)
{
    const double h = 0.7;
    const Kernel k(h);
    const double R = Kernel::supportRatio * h;
    // Integral of W over the plane/space by the radial rule (2 pi r or 4 pi r^2), fine midpoint
    // quadrature: 1e-6 is far below any normalisation slip (a wrong constant is off by >1%).
    const int n = 200000;
    double integral = 0;
    for (int i = 0; i < n; ++i)
    {
        const double r = (i + 0.5) * R / n;
        integral += k.W(r) * (dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r) * R / n;
    }
    EXPECT_NEAR(integral, 1.0, 1e-6) << Kernel::typeName << " " << dim << "D";
    // dW/dr against a central difference: 1e-6 relative to the kernel's scale.
    for (double q = 0.05; q < Kernel::supportRatio; q += 0.1)
    {
        const double r = q * h, e = 1e-6 * h;
        const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
        EXPECT_NEAR(k.dWdr(r), fd, 1e-6 * k.W(0) / h) << Kernel::typeName << " q=" << q;
    }
    EXPECT_EQ(k.W(R * 1.0001), 0.0);
    EXPECT_EQ(k.dWdr(R * 1.0001), 0.0);
}

// Sums over a lattice of spacing dx with the support radius at 3 dx (h = 1.5 dx for the 2h
// kernels, h = dx for the quintic): the zeroth moment sum V W, the gradient sum V gradW (zero in
// the continuum) and sum V (x_j - x_i) (x) gradW = I.
template<int Dim, class Kernel>
void checkLatticeMoments()
{
    const double dx = 0.01, h = 3 * dx / Kernel::supportRatio, V = std::pow(dx, Dim);
    const Kernel k(h);
    double sumW = 0;
    Vector<Dim> sumGrad = Vector<Dim>::Zero();
    Tensor<Dim> moment = Tensor<Dim>::Zero();
    const Vector<Dim> xi = Vector<Dim>::Constant(0.3 * dx);  // off-lattice, to break symmetry
    forEachLatticeOffset<Dim>(dx, 3 * dx, [&](const Vector<Dim>& xj) {
        const Vector<Dim> rij = xi - xj;
        const double r = rij.norm();
        sumW += V * k.W(r);
        const Vector<Dim> g = gradW(k, rij, r);
        sumGrad += V * g;
        moment += V * (xj - xi) * g.transpose();
    });
    // At this resolution lattice sums differ from the integrals by about 1%; 3% is the
    // discretisation level SPH accepts, while a wrong kernel or gradient is off by far more.
    EXPECT_NEAR(sumW, 1.0, 0.03) << Kernel::typeName;
    EXPECT_LT(sumGrad.norm() * h, 0.03) << Kernel::typeName;
    EXPECT_LT((moment - Tensor<Dim>::Identity()).norm(), 0.03 * Dim) << Kernel::typeName;
}

}  // namespace

TEST(Kernels, normalisationAndDerivative)
{
    checkKernel<CubicSpline<2>>(2);
    checkKernel<CubicSpline<3>>(3);
    checkKernel<QuinticSpline<2>>(2);
    checkKernel<QuinticSpline<3>>(3);
    checkKernel<WendlandC2<2>>(2);
    checkKernel<WendlandC2<3>>(3);
    checkKernel<WendlandC4<2>>(2);
    checkKernel<WendlandC4<3>>(3);
}

TEST(Kernels, latticeMoments)
{
    checkLatticeMoments<2, CubicSpline<2>>();
    checkLatticeMoments<3, CubicSpline<3>>();
    checkLatticeMoments<2, QuinticSpline<2>>();
    checkLatticeMoments<3, QuinticSpline<3>>();
    checkLatticeMoments<2, WendlandC2<2>>();
    checkLatticeMoments<3, WendlandC2<3>>();
    checkLatticeMoments<2, WendlandC4<2>>();
    checkLatticeMoments<3, WendlandC4<3>>();
}

TEST(Kernels, runTimeSelection)
{
    const Dictionary d = Dictionary::parse("kernel WendlandC2;\nbad cubicSpine;\n", "system/sphSchemes");
    EXPECT_EQ(readKernelType(d, "kernel"), KernelType::WendlandC2);
    EXPECT_DOUBLE_EQ(supportRatio(KernelType::quinticSpline), 3.0);
    // Dispatch reaches the concrete type.
    const double w0 = withKernel<2>(KernelType::WendlandC2, 1.0, [](const auto& k) { return k.W(0); });
    EXPECT_DOUBLE_EQ(w0, 7.0 / (4 * M_PI));
    try
    {
        readKernelType(d, "bad");
        FAIL() << "an unknown kernel must be refused";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("system/sphSchemes:2: entry 'bad': Unknown kernel type 'cubicSpine' (did you mean 'cubicSpline'?)"), std::string::npos) << m;
        EXPECT_NE(m.find("Valid kernel types are: (cubicSpline quinticSpline WendlandC2 WendlandC4)"), std::string::npos) << m;
    }
}

// The names, the selection and the dispatch are one list (KernelList): each listed name selects
// and dispatches to the kernel of that name, in both dimensions.
TEST(Kernels, namesSelectionAndDispatchAreOneTable)
{
    EXPECT_EQ(kernelNames(), (std::vector<std::string>{"cubicSpline", "quinticSpline", "WendlandC2", "WendlandC4"}));
    for (const std::string& name : kernelNames())
    {
        const KernelType type = readKernelType(Dictionary::parse("kernel " + name + ";", "system/sphSchemes"), "kernel");
        EXPECT_EQ(withKernel<2>(type, 1.0, [](const auto& k) { return std::string(std::decay_t<decltype(k)>::typeName); }), name);
        EXPECT_EQ(withKernel<3>(type, 1.0, [](const auto& k) { return std::string(std::decay_t<decltype(k)>::typeName); }), name);
    }
}
