// OrderFreeSum: a sum of doubles with the same bits in any order and any split among processes,
// which is what lets a run across processes give its serial run's bits (the DEM's stiffness
// comes from the grains' mean mass).

#include "primitives/OrderFreeSum.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sphdem;

namespace
{

// Terms of mixed signs and magnitudes over 30 orders, where the order of a plain sum shows.
std::vector<double> mixedTerms()
{
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> mantissa(-1, 1);
    std::uniform_int_distribution<int> exponent(-60, 40);
    std::vector<double> x(5000);
    for (double& v : x) v = std::ldexp(mantissa(random), exponent(random));
    return x;
}

double orderFree(const std::vector<double>& x)
{
    OrderFreeSum s;
    for (double v : x) s.add(v);
    return s.value();
}

}  // namespace

TEST(OrderFreeSum, givesTheSameBitsInAnyOrder)
{
    std::vector<double> x = mixedTerms();
    const double sum = orderFree(x);
    std::mt19937_64 random(11);
    bool plainSumChanged = false;
    double plain = 0;
    for (double v : x) plain += v;
    for (int trial = 0; trial < 5; ++trial)
    {
        std::shuffle(x.begin(), x.end(), random);
        EXPECT_EQ(orderFree(x), sum) << "trial " << trial;
        double again = 0;
        for (double v : x) again += v;
        plainSumChanged = plainSumChanged || again != plain;
    }
    EXPECT_TRUE(plainSumChanged) << "the terms do not test anything: a plain sum gave one value in every order";
}

TEST(OrderFreeSum, partsAddedAcrossProcessesGiveTheWholeSum)
{
    // Three "processes" hold uneven shares; their parts added element by element (as MPI_SUM of
    // 64-bit integers does) give the single sum's bits.
    const std::vector<double> x = mixedTerms();
    OrderFreeSum share[3];
    for (std::size_t i = 0; i < x.size(); ++i) share[i < 100 ? 0 : i < 3000 ? 1 : 2].add(x[i]);
    for (int p = 1; p < 3; ++p)
        for (std::size_t k = 0; k < share[0].parts().size(); ++k) share[0].parts()[k] += share[p].parts()[k];
    EXPECT_EQ(share[0].value(), orderFree(x));
}

TEST(OrderFreeSum, isTheExactSumRounded)
{
    // Exact totals: terms that cancel leave the small ones (a plain sum loses them); the double
    // made from them is near the true sum (here within an ulp of 1).
    EXPECT_EQ(orderFree({1e20, 3.0, -1e20, 4.0}), 7.0);
    EXPECT_EQ(orderFree({1.0, std::ldexp(1.0, -80), -1.0}), std::ldexp(1.0, -80));
    std::vector<double> tenth(10, 0.1);
    EXPECT_NEAR(orderFree(tenth), 1.0, 2.3e-16);
    EXPECT_EQ(orderFree({}), 0.0);
    EXPECT_EQ(orderFree({std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()}),
              std::numeric_limits<double>::max());
    EXPECT_EQ(orderFree({-2.5, -0.25}), -2.75);
}

TEST(OrderFreeSum, aTermNotFiniteMakesTheSumNaN)
{
    EXPECT_TRUE(std::isnan(orderFree({1.0, std::nan(""), 2.0})));
    EXPECT_TRUE(std::isnan(orderFree({1.0, HUGE_VAL})));
}
