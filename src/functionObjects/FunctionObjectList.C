#include "FunctionObjectList.H"

#include "error/FatalError.H"

namespace sphdem
{

template<int Dim>
FunctionObjectList<Dim>::FunctionObjectList(const Dictionary& controlDict, const FunctionObjectContext& context, PhaseTimers& timers)
    : timers_(timers), phase_(timers.phase("function objects"))
{
    const Dictionary* functions = controlDict.findDict("functions");
    if (!functions) return;
    for (const Entry& e : functions->entries())
    {
        if (!e.isDict())
            throw FatalError(e.file, e.line, functions->where(e.keyword()) + ": expected a function object dictionary "
                             "(<name> { type <type>; ... }), found a plain entry");
        const Dictionary& d = e.dict();
        if (!d.getOrDefault<bool>("enabled", true)) continue;
        objects_.push_back(FunctionObject<Dim>::New(e.keyword(), d, context));
    }
}

template<int Dim>
void FunctionObjectList<Dim>::start(const RunState<Dim>& state)
{
    for (auto& f : objects_) f->start(state);
}

template<int Dim>
void FunctionObjectList<Dim>::execute(const RunState<Dim>& state)
{
    if (objects_.empty()) return;
    PhaseTimers::Scope s(timers_, phase_);
    for (auto& f : objects_) f->execute(state);
}

template<int Dim>
bool FunctionObjectList<Dim>::anyDue(const RunState<Dim>& state) const
{
    for (const auto& f : objects_)
        if (f->due(state)) return true;
    return false;
}

template class FunctionObjectList<2>;
template class FunctionObjectList<3>;

}  // namespace sphdem
