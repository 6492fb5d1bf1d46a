// RecordingSink's store: reserved ahead and backed by huge pages where the kernel allows (see
// trace_sink.hpp for why: page faults, not copying, were most of what recording cost).
#include "hyposcope/trace/trace_sink.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hyposcope {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
#if defined(__linux__)
// MADV_COLLAPSE (Linux 6.1); older kernels refuse it with EINVAL, which costs nothing.
constexpr int kMadviseCollapse = 25;
#endif
// 34 MiB of address space (~405 000 events, touched only as events arrive) to start with: above
// glibc's largest dynamic mmap threshold (32 MiB), so the store is always a mapping of its own.
constexpr std::size_t kInitialBytes = 17 * kHugePage;

// Events that fit in `bytes` less the allocator's header, so that the allocation is a whole number
// of huge pages: Linux (6.7 on) places anonymous mappings of such lengths on a 2 MiB boundary,
// which lets the store's first pages be huge ones too. When it does not, nothing is lost but the
// huge pages of the unaligned head.
constexpr std::size_t eventsIn(std::size_t bytes) { return (bytes - 64) / sizeof(Event); }

// Asks for transparent huge pages over the 2 MiB-aligned part of a range. Advice only: with THP
// off (or on another system) it does nothing, and the store works the same on 4 KiB pages.
void adviseHugePages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  // The allocator's header sits in the first page, already written: with the mapping on a huge
  // page boundary, that first block is included and collapsed now (one huge page in place of the
  // 4 KiB one), else it would fill page by page.
  const std::uintptr_t head = start & ~(kHugePage - 1);
  const bool aligned = start - head < 4096;
  const std::uintptr_t begin = aligned ? head : head + kHugePage;
  const std::uintptr_t end = (start + bytes) & ~(kHugePage - 1);
  if (end <= begin) return;
  (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  if (aligned) (void)madvise(reinterpret_cast<void*>(head), kHugePage, kMadviseCollapse);
#endif
}

}  // namespace

RecordingSink::RecordingSink() { grow(); }

void RecordingSink::grow() {
  // A new store is advised before anything is written to it, so moving in already uses huge pages.
  std::vector<Event> bigger;
  bigger.reserve(eventsIn(std::max(kInitialBytes, 2 * (events_.capacity() * sizeof(Event) + 64))));
  adviseHugePages(bigger.data(), bigger.capacity() * sizeof(Event));
  bigger.insert(bigger.end(), std::make_move_iterator(events_.begin()), std::make_move_iterator(events_.end()));
  events_ = std::move(bigger);
}

}  // namespace hyposcope
