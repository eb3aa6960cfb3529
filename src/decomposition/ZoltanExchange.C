#include "ZoltanExchange.H"
#include "error/FatalError.H"

#include <mpi.h>
#include <zoltan.h>
#include <zoltan_comm.h>

#include <climits>
#include <string>

namespace sphdem
{

ZoltanExchange::ZoltanExchange(const std::vector<int>& destinations, int tag) : sent_(destinations.size()), tag_(tag)
{
    std::vector<int> procs(destinations);
    procs.push_back(0);  // (a valid pointer when there is nothing to send)
    int received = 0;
    if (Zoltan_Comm_Create(&plan_, int(destinations.size()), procs.data(), MPI_COMM_WORLD, tag_, &received) != ZOLTAN_OK)
        throw FatalError("Zoltan could not plan an exchange of " + std::to_string(destinations.size()) + " items between processes");
    received_ = std::size_t(received);
}

ZoltanExchange::~ZoltanExchange()
{
    Zoltan_Comm_Destroy(&plan_);
}

void ZoltanExchange::exchange(std::vector<char>& send, std::size_t bytes, std::vector<char>& received)
{
    if (bytes > std::size_t(INT_MAX) || send.size() != sent_ * bytes)
        throw FatalError("an exchange between processes was given " + std::to_string(send.size()) + " bytes for "
                         + std::to_string(sent_) + " items of " + std::to_string(bytes));
    received.resize(received_ * bytes + 1);
    char dummy = 0;  // (Zoltan only reads `send`, through a pointer that is not const)
    if (Zoltan_Comm_Do(plan_, tag_ + 1, send.empty() ? &dummy : send.data(), int(bytes), received.data()) != ZOLTAN_OK)
        throw FatalError("Zoltan's exchange of " + std::to_string(sent_) + " items between processes failed");
    received.resize(received_ * bytes);
}

}  // namespace sphdem
