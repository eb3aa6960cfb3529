#pragma once
// An irregular exchange between the processes of a run, on Zoltan's communication package: each
// process names the destination of each of its items once (the plan), then sends records of any
// fixed size along that plan as often as it likes (a ghost layer is refreshed every DEM
// sub-step on the plan made when it was built). Items arrive grouped by sender, in rank order,
// each sender's in the order it listed them: the same order every time.

#include <memory>
#include <vector>

struct Zoltan_Comm_Obj;

namespace sphdem
{

class ZoltanExchange
{
public:
    // Every process together; `destinations[k]` is the rank item k goes to.
    ZoltanExchange(const std::vector<int>& destinations, int tag);
    ~ZoltanExchange();
    ZoltanExchange(const ZoltanExchange&) = delete;
    ZoltanExchange& operator=(const ZoltanExchange&) = delete;

    std::size_t received() const { return received_; }
    // Sends items of `bytes` each (`send` holds them in the order of the destinations, and is
    // only read); every process together.
    void exchange(std::vector<char>& send, std::size_t bytes, std::vector<char>& received);

private:
    Zoltan_Comm_Obj* plan_ = nullptr;
    std::size_t sent_ = 0, received_ = 0;
    int tag_;
};

}  // namespace sphdem
