#pragma once
// constant/couplingProperties: how the water and the grains act on each other.
//     dragModel       DiFelice;   // DiFelice | Gidaspow | Stokes | transmissive (DragModel.H)
//     couplingLength  3;          // h_c, the kernel support of porosity and exchange, in largest
//                                 // grain diameters (>= 2: a kernel must hold tens of grains)
//     minPorosity     0.2;        // floor of the porosity from grains: set it just below the bed's
//                                 // (below a dense pack's only drained pores: doc/coupling.md)
//     coupling        twoWay;     // twoWay | oneWay: the water feels nothing of the grains (no
//                                 // porosity, no reaction): dilute grains, and the single-grain
//                                 // verification, whose ODE assumes undisturbed water
//     forces
//     {
//         pressureGradient yes;   // -V_s grad p: buoyancy and seepage pressure (the default)
//         buoyancy         no;    // rho_f V_s g (Archimedes in still water): only instead of
//                                 // pressureGradient, which already contains it
//     }
// Both forces on would count the buoyancy twice and are refused, naming the file and entries.

#include "dictionary/Dictionary.H"

#include <filesystem>

namespace sphdem
{

struct CouplingSettings
{
    Dictionary dict;               // the file, for the drag model's selection
    double couplingLengthRatio = 3;
    double minPorosity = 0.2;
    bool pressureGradientForce = true;
    bool archimedesBuoyancy = false;
    bool twoWay = true;

    static CouplingSettings read(const std::filesystem::path& caseDir);
    static CouplingSettings parse(Dictionary dict);
};

}  // namespace sphdem
