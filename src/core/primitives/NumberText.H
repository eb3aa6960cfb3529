#pragma once
// A number as a message shows it: six significant digits in the shorter of the fixed and the
// exponent forms ("0.0001", "2.94118e+26"). std::to_string's fixed six decimals showed a step of
// 1e-7 s as 0.000000 and a speed of 3e26 m/s with 27 digits.

#include <sstream>
#include <string>

namespace sphdem
{

inline std::string numberText(double value)
{
    std::ostringstream os;
    os.precision(6);
    os << value;
    return os.str();
}

}  // namespace sphdem
