#pragma once
// Case-wide settings that several programs read: gravity (constant/g) and the kernel with its
// smoothing-length ratio (system/sphSchemes).

#include "kernels/Kernels.H"

#include <filesystem>

namespace sphdem
{

// constant/g, OpenFOAM style ("value (0 -9.81 0);", always three components). A 2D case needs
// a zero z component. A missing file means no gravity.
template<int Dim>
Vector<Dim> readGravity(const std::filesystem::path& caseDir);

struct KernelSettings
{
    KernelType kernel = KernelType::WendlandC2;
    double smoothingLengthRatio = 1.3;  // h / particle spacing
    // Kernel support radius in particle spacings.
    double supportRatio() const { return sphdem::supportRatio(kernel) * smoothingLengthRatio; }
};

// system/sphSchemes: "kernel WendlandC2; smoothingLengthRatio 1.3;" (both optional).
KernelSettings readKernelSettings(const std::filesystem::path& caseDir);

extern template Vector<2> readGravity<2>(const std::filesystem::path&);
extern template Vector<3> readGravity<3>(const std::filesystem::path&);

}  // namespace sphdem
