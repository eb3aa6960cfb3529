#pragma once
// The function objects of system/controlDict's `functions` dictionary (none if it is absent), in
// the order given; an entry with `enabled false;` is skipped. Their cost is the run's
// "function objects" phase.

#include "FunctionObject.H"
#include "profiling/PhaseTimers.H"

#include <memory>
#include <vector>

namespace sphdem
{

template<int Dim>
class FunctionObjectList
{
public:
    FunctionObjectList(const Dictionary& controlDict, const FunctionObjectContext& context, PhaseTimers& timers);

    bool empty() const { return objects_.empty(); }
    std::size_t size() const { return objects_.size(); }
    const FunctionObject<Dim>& operator[](std::size_t k) const { return *objects_[k]; }

    void start(const RunState<Dim>& state);
    void execute(const RunState<Dim>& state);
    // Whether one of them measures at this step (a run in parallel gathers the grains for it).
    bool anyDue(const RunState<Dim>& state) const;

private:
    std::vector<std::unique_ptr<FunctionObject<Dim>>> objects_;
    PhaseTimers& timers_;
    std::size_t phase_;
};

extern template class FunctionObjectList<2>;
extern template class FunctionObjectList<3>;

}  // namespace sphdem
