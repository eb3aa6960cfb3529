#pragma once
// Zoltan's geometric partition of weighted points into the subdomains of a DecompositionSettings:
// on one process (decomposePar), or across the processes of a run (ZoltanRegions).

#include "DecompositionSettings.H"
#include "primitives/Vector.H"

#include <memory>
#include <vector>

struct Zoltan_Struct;

namespace sphdem
{

// The subdomain (0 .. settings.subdomains-1) of each point. Deterministic: the same points and
// weights give the same parts. FatalError if Zoltan fails.
template<int Dim>
std::vector<int> partitionPoints(const std::vector<Vector<Dim>>& points, const std::vector<double>& weights,
                                 const DecompositionSettings& settings);

struct ZoltanDeleter
{
    void operator()(Zoltan_Struct* z) const;
};

// The subdomains of a run across processes, one per process: Zoltan's partition of the
// processes' points, its cuts kept, so that afterwards any point finds its owner and any box the
// subdomains it meets (which is what moving particles and sending ghosts ask).
template<int Dim>
class ZoltanRegions
{
public:
    explicit ZoltanRegions(DecompositionSettings settings) : settings_(std::move(settings)) {}
    // Every process together, with its own points and weights.
    void partition(const std::vector<Vector<Dim>>& x, const std::vector<double>& weights);
    bool partitioned() const { return bool(zoltan_); }
    int owner(const Vector<Dim>& x) const;
    // The processes whose subdomains meet the box (this one's among them).
    void owners(const Vector<Dim>& lower, const Vector<Dim>& upper, std::vector<int>& procs) const;

private:
    DecompositionSettings settings_;
    std::unique_ptr<Zoltan_Struct, ZoltanDeleter> zoltan_;
};

extern template class ZoltanRegions<2>;
extern template class ZoltanRegions<3>;

extern template std::vector<int> partitionPoints<2>(const std::vector<Vector<2>>&, const std::vector<double>&, const DecompositionSettings&);
extern template std::vector<int> partitionPoints<3>(const std::vector<Vector<3>>&, const std::vector<double>&, const DecompositionSettings&);

}  // namespace sphdem
