// The overload set for std::visit over the closed variants (events, scene layers). Visitors name
// every alternative and have no catch-all, so a new alternative fails to compile where unhandled.
#pragma once

namespace hyposcope {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace hyposcope
