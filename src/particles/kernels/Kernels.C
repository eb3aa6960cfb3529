#include "Kernels.H"
#include "runTimeSelection/RunTimeSelection.H"

namespace sphdem
{

namespace
{
const std::vector<std::pair<std::string, KernelType>>& kernelTable()
{
    static const std::vector<std::pair<std::string, KernelType>> table{
        {CubicSpline<2>::typeName, KernelType::cubicSpline},
        {QuinticSpline<2>::typeName, KernelType::quinticSpline},
        {WendlandC2<2>::typeName, KernelType::WendlandC2},
        {WendlandC4<2>::typeName, KernelType::WendlandC4}};
    return table;
}
}  // namespace

const std::vector<std::string>& kernelNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& item : kernelTable()) n.push_back(item.first);
        return n;
    }();
    return names;
}

KernelType readKernelType(const Dictionary& dict, const std::string& key)
{
    return selectNamed(dict, key, kernelTable(), "kernel");
}

double supportRatio(KernelType type)
{
    return withKernel<2>(type, 1.0, [](const auto& k) { return std::decay_t<decltype(k)>::supportRatio; });
}

}  // namespace sphdem
