#pragma once
// A sum of doubles whose bits depend neither on the order of its terms nor on how they are split
// among processes. Each term is split exactly into integer parts by its binary exponent; integers
// add exactly, so the parts' totals are the same however they were added, and the double is made
// from the totals in one fixed order. A run across processes adds its processes' parts element
// by element (a sum of 64-bit integers) and gets what the serial run gets, to the bit. The double
// is near the exact sum, not always its correctly rounded value: what matters here is that it is
// the same however it was added. (Exact totals for up to 2^35 terms: each part is at most 2^27
// in magnitude.)

#include <cmath>
#include <cstdint>
#include <vector>

namespace sphdem
{

class OrderFreeSum
{
public:
    OrderFreeSum() : parts_(2 * exponents + 1, 0) {}

    void add(double x)
    {
        if (x == 0) return;
        if (!std::isfinite(x))
        {
            ++parts_.back();
            return;
        }
        int e;
        const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1, e >= minExponent
        const std::int64_t m = std::int64_t(std::ldexp(f, mantissaBits));  // exact: |m| < 2^53
        const std::int64_t low = m & (half - 1), high = (m - low) / half;  // m = high 2^26 + low, 0 <= low < 2^26
        const std::size_t bin = 2 * std::size_t(e - minExponent);
        parts_[bin] += high;
        parts_[bin + 1] += low;
    }

    // The exact totals (and the count of non-finite terms last), for a sum across processes.
    std::vector<std::int64_t>& parts() { return parts_; }

    // The sum (NaN if a term was not finite), rounded from the exact totals, the largest first.
    double value() const
    {
        if (parts_.back() > 0) return std::nan("");
        double sum = 0;
        for (int k = exponents - 1; k >= 0; --k)
        {
            const std::size_t bin = 2 * std::size_t(k);
            const int scale = k + minExponent - mantissaBits;
            sum += std::ldexp(double(parts_[bin]), scale + halfBits) + std::ldexp(double(parts_[bin + 1]), scale);
        }
        return sum;
    }

private:
    static constexpr int mantissaBits = 53, halfBits = 26;
    static constexpr std::int64_t half = std::int64_t(1) << halfBits;
    static constexpr int minExponent = -1073, exponents = 1024 - minExponent + 1;  // frexp's range for doubles
    std::vector<std::int64_t> parts_;
};

}  // namespace sphdem
