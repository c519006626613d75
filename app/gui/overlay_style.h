#pragma once
// The colours and outlines of the GUI's edit overlays in the 3-D view (selection, drags, handles, the polygon
// being drawn), shared by the window and the polygon tool.
#include <array>
#include <string>
#include <vector>

#include "render/snapshot.h"

namespace stride::app::gui {

inline constexpr std::array<float, 4> kSelectedRgba{1.0f, 0.85f, 0.1f, 1.0f};
inline constexpr std::array<float, 4> kDragRgba{1.0f, 0.85f, 0.1f, 0.5f};
inline constexpr std::array<float, 4> kPathRgba{0.2f, 0.6f, 1.0f, 0.8f};
inline constexpr std::array<float, 4> kHandleRgba{1.0f, 0.55f, 0.1f, 1.0f};
inline constexpr std::array<float, 4> kCloseRgba{1.0f, 0.55f, 0.1f, 0.35f};  ///< a drawn polygon's first vertex
inline constexpr std::array<float, 4> kHullRgba{0.95f, 0.25f, 0.2f, 0.9f};   ///< the hull a non-convex one becomes

/// A closed outline just above the 0.8 m obstacle prisms.
inline render::OverlayPolyline outline(const std::vector<Vec2>& pts, const std::array<float, 4>& rgba,
                                       const std::string& tag) {
  render::OverlayPolyline pl;
  pl.points = pts;
  pl.closed = true;
  pl.rgba = rgba;
  pl.width = 0.03;
  pl.z = 0.82;
  pl.tag = tag;
  return pl;
}

}  // namespace stride::app::gui
