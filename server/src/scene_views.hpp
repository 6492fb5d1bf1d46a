// The scene of a step for a view, built incrementally by a TraceSceneBuilder kept per view on the
// trace's entry (a few per trace, least recently used dropped): snapshots, layouts and picking
// all go through here, so a click lands on what the picture showed.
#pragma once

#include <cstdint>

#include "hyposcope/scene/scene.hpp"
#include "routes.hpp"
#include "view_params.hpp"

namespace hyposcope::server {

struct BuiltView {
  Scene scene;  // a copy: polyline geometry is shared with the builder's scene, copy on write
  int width = 0;
  int height = 0;
};

// Needs the session's lock (held by `locked`). 409 when the trace's problem was not found.
[[nodiscard]] Checked<BuiltView> buildView(ServerContext& ctx, LockedSession& locked, std::uint64_t step,
                                           const ViewRequest& view);

// The locked session of trace `id`, the step of q's "step", and that step built for the view.
struct LockedView {
  LockedSession locked;
  std::uint64_t step = 0;
  BuiltView built;
};
[[nodiscard]] Checked<LockedView> lockAndBuildView(ServerContext& ctx, QueryReader& q, const std::string& id,
                                                   const ViewRequest& view);

}  // namespace hyposcope::server
