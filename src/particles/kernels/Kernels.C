#include "Kernels.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <string_view>
#include <utility>

namespace sphdem
{

namespace
{

template<std::size_t... I>
std::vector<std::pair<std::string, KernelType>> namesOf(std::index_sequence<I...>)
{
    return {{std::tuple_element_t<I, KernelList<2>>::typeName, KernelType(I)}...};
}

// A KernelType is a position in KernelList: each must name the kernel there.
template<KernelType T>
constexpr std::string_view nameAt()
{
    return std::tuple_element_t<std::size_t(T), KernelList<2>>::typeName;
}
static_assert(nameAt<KernelType::cubicSpline>() == "cubicSpline" && nameAt<KernelType::quinticSpline>() == "quinticSpline"
              && nameAt<KernelType::WendlandC2>() == "WendlandC2" && nameAt<KernelType::WendlandC4>() == "WendlandC4");

// KernelList's names, each with its position.
const std::vector<std::pair<std::string, KernelType>>& kernelTable()
{
    static const std::vector<std::pair<std::string, KernelType>> table =
        namesOf(std::make_index_sequence<std::tuple_size_v<KernelList<2>>>());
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
