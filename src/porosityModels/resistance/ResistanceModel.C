#include "ResistanceModel.H"

namespace sphdem
{

// The one instance of the closures' table (ResistanceModel.H declares it extern).
template class RunTimeSelectionTable<ResistanceModel, const Dictionary&>;

std::vector<std::string> ResistanceModel::names() { return Table::names(); }

std::unique_ptr<ResistanceModel> ResistanceModel::New(const Dictionary& dict)
{
    return Table::New("resistanceModel", dict, "resistanceModel", dict);
}

}  // namespace sphdem
