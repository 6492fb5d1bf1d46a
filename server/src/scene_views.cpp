#include "scene_views.hpp"

namespace hyposcope::server {

namespace {
// Views kept per trace: the page's main view, a compare view, and room for a script's.
constexpr std::size_t kViewsPerTrace = 4;
}  // namespace

Checked<BuiltView> buildView(ServerContext& ctx, LockedSession& locked, std::uint64_t step, const ViewRequest& view) {
  DebugSession& session = *locked.session;
  auto source = session.sceneSource();
  if (!source) {
    const Error* e = session.problemError();
    return ApiError{409, "trace", "cannot draw this trace: " + (e ? e->message : std::string("its problem is unknown"))};
  }
  auto options = resolveView(view, session.hypothesisCount());
  if (!options) return options.error();
  auto state = session.stateAt(step);
  if (!state) return ApiError{500, "step", state.error().message};

  auto& views = locked.entry->views;
  const std::string key = view.sceneKey();
  auto it = std::find_if(views.begin(), views.end(), [&](const SceneView& v) { return v.key == key; });
  if (it == views.end()) {
    views.push_front(SceneView{key, TraceSceneBuilder(source)});
    while (views.size() > kViewsPerTrace) views.pop_back();
  } else {
    views.splice(views.begin(), views, it);
  }
  auto scene = views.front().builder.update(*state, *options);
  if (!scene) return ApiError{500, "", "cannot build the scene: " + scene.error().message};
  BuiltView out{**scene, 0, 0};
  out.scene.layout.fillArea = view.fill;
  std::tie(out.width, out.height) = imageSize(view, out.scene, ctx.options.maxImageSide);
  return out;
}

Checked<LockedView> lockAndBuildView(ServerContext& ctx, QueryReader& q, const std::string& id, const ViewRequest& view) {
  auto locked = lockSession(ctx, id);
  if (!locked) return locked.error();
  auto step = stepOf(q, *locked->session);
  if (!step) return step.error();
  auto built = buildView(ctx, *locked, *step, view);
  if (!built) return built.error();
  return LockedView{std::move(*locked), *step, std::move(*built)};
}

}  // namespace hyposcope::server
