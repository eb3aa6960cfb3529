#include "DecompositionMethod.H"

namespace sphdem
{

template class RunTimeSelectionTable<DecompositionMethod, const Dictionary&>;

}  // namespace sphdem
