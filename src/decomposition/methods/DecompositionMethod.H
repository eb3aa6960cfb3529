#pragma once
// A geometric decomposition method of system/decomposeParDict (`method rcb;` with its optional
// `rcbCoeffs { ... }`, as OpenFOAM's methods read <method>Coeffs). Every method is one of Zoltan's
// geometric partitioners; a method turns its coefficients into Zoltan's parameters. Methods
// register themselves in their own files, so an unknown name is answered with the valid ones.

#include "dictionary/Dictionary.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <string>
#include <utility>
#include <vector>

namespace sphdem
{

class DecompositionMethod
{
public:
    // Zoltan's parameter names and values (LB_METHOD and the method's own).
    using Parameters = std::vector<std::pair<std::string, std::string>>;
    // Built from the method's coefficients: <method>Coeffs, or an empty dictionary in its place.
    using Table = RunTimeSelectionTable<DecompositionMethod, const Dictionary& /*coeffs*/>;

    virtual ~DecompositionMethod() = default;
    virtual Parameters zoltanParameters() const = 0;
    // One line for the log ("recursive coordinate bisection, rectilinear blocks").
    virtual std::string describe() const = 0;
};

// Zoltan's yes/no parameter value of a switch.
inline std::string zoltanSwitch(bool on) { return on ? "1" : "0"; }

extern template class RunTimeSelectionTable<DecompositionMethod, const Dictionary&>;

}  // namespace sphdem
