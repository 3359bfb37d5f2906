#include "frame_labels.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace dynav {
namespace {

enum class Swatch { kDisk, kLine, kDashedLine, kSquare, kOutline, kShade, kCross };

struct LegendEntry {
  Swatch swatch;
  Rgba colour;
  const char* label;
  const char* final_label = nullptr;  // the final frame's, when it differs
};

constexpr LegendEntry kCommonLegend[] = {
    {Swatch::kDisk, kRobotColour, "robot"},
    {Swatch::kLine, kRobotPathColour, "path"},
    {Swatch::kDashedLine, kPlannedPathColour, "plan"},
    {Swatch::kDisk, kObstacleColour, "obstacle + trail", "obstacle at the end + trail"},
    {Swatch::kSquare, kStartColour, "start"},
    {Swatch::kSquare, kGoalColour, "goal"},
    {Swatch::kOutline, kScopeColour, "local scope"},
    {Swatch::kSquare, kStaticCellColour, "static"},
};
// The swatch that stands for an overlay of each kind.
Swatch OverlaySwatch(OverlayKind kind) {
  switch (kind) {
    case OverlayKind::kCells:
      return Swatch::kShade;
    case OverlayKind::kPaths:
      return Swatch::kDashedLine;
    case OverlayKind::kDisks:
      return Swatch::kOutline;
  }
  return Swatch::kShade;
}

// The frame's legend: the common entries, a crowd's agent goals, then the planner's overlays in the
// order it hands them out, each with the label it has in this frame.
std::vector<std::pair<LegendEntry, std::string>> LegendOf(const FrameSnapshot& frame) {
  // The final frame draws the obstacles where the run ended, after the
  // robot's whole path: say so, or a path seems to run through one.
  const bool final_frame = !frame.outcome.empty() && frame.outcome != "running";
  std::vector<std::pair<LegendEntry, std::string>> legend;
  for (const LegendEntry& entry : kCommonLegend)
    legend.emplace_back(entry, final_frame && entry.final_label != nullptr ? entry.final_label : entry.label);
  // A crowd's agents head for goals (docs/MODEL.md, "Crowds").
  if (std::any_of(frame.obstacles.begin(), frame.obstacles.end(), [](const FrameObstacle& o) { return o.has_goal; }))
    legend.emplace_back(LegendEntry{Swatch::kCross, kObstacleColour, ""}, "agent goal");
  for (const Overlay& overlay : frame.overlays)
    legend.emplace_back(LegendEntry{OverlaySwatch(overlay.kind), OverlayColour(frame, overlay), ""}, overlay.label);
  // The sensor's, short: the line has no room to spare (beams that hit an
  // obstacle are orange, docs/MODEL.md).
  if (frame.sensor.shown) {
    legend.emplace_back(LegendEntry{Swatch::kShade, kFieldOfViewColour, ""}, "view");
    if (!frame.sensor.beam_ends.empty())
      legend.emplace_back(LegendEntry{Swatch::kLine, BlendOver(kBeamColour, kBackgroundColour), ""}, "beams");
    legend.emplace_back(LegendEntry{Swatch::kOutline, kEstimateColour, ""}, "sensed");
  }
  return legend;
}

constexpr Rgba kLabelKeyColour{96, 96, 96, 255};

void PutPixel(int x, int y, Rgba colour, Image* image) {
  if (x < 0 || y < 0 || x >= image->width || y >= image->height) return;
  std::uint8_t* p = &image->pixels[(static_cast<std::size_t>(y) * image->width + x) * 4];
  p[0] = colour.r;
  p[1] = colour.g;
  p[2] = colour.b;
  p[3] = 255;
}

void FillRect(int x0, int y0, int x1, int y1, Rgba colour, Image* image) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) PutPixel(x, y, colour, image);
  }
}

// Draws the swatch into the box [x, x + side) x [top, top + side); lines are
// twice as wide. Returns the swatch's width.
// The width DrawSwatch takes: lines are twice as long as the rest.
int SwatchWidth(Swatch swatch, int side) {
  return swatch == Swatch::kLine || swatch == Swatch::kDashedLine ? 2 * side : side;
}

int DrawSwatch(Swatch swatch, Rgba colour, int x, int top, int side, Image* image) {
  const int thick = std::max(2, side / 4);
  const int mid = top + side / 2;
  switch (swatch) {
    case Swatch::kDisk: {
      const double r = side / 2.0;
      for (int y = 0; y < side; ++y) {
        for (int i = 0; i < side; ++i) {
          if (std::hypot(i + 0.5 - r, y + 0.5 - r) < r) PutPixel(x + i, top + y, colour, image);
        }
      }
      break;
    }
    case Swatch::kLine:
      FillRect(x, mid - thick / 2, x + 2 * side, mid - thick / 2 + thick, colour, image);
      return 2 * side;
    case Swatch::kDashedLine:
      for (int i = 0; i < 2 * side; i += 2 * thick) {
        FillRect(x + i, mid - thick / 2, x + std::min(2 * side, i + thick), mid - thick / 2 + thick,
                 colour, image);
      }
      return 2 * side;
    case Swatch::kSquare:
      FillRect(x, top, x + side, top + side, colour, image);
      break;
    case Swatch::kOutline:
      FillRect(x, top, x + side, top + thick, colour, image);
      FillRect(x, top + side - thick, x + side, top + side, colour, image);
      FillRect(x, top, x + thick, top + side, colour, image);
      FillRect(x + side - thick, top, x + side, top + side, colour, image);
      break;
    case Swatch::kShade:
      FillRect(x, top, x + side, top + side, BlendOver(colour, kBackgroundColour), image);
      break;
    case Swatch::kCross:
      FillRect(x, mid - thick / 2, x + side, mid - thick / 2 + thick, colour, image);
      FillRect(x + side / 2 - thick / 2, top, x + side / 2 - thick / 2 + thick, top + side, colour, image);
      break;
  }
  return side;
}

int LegendSwatchSide(const FrameLayout& layout) { return std::max(5, layout.legend_font_px * 3 / 4); }

// Where each legend entry starts: left to right, and on the next line where
// an entry would pass the right edge (a lidar's or a crowd's frame lists more
// than one line holds).
struct LegendSpot {
  int line;
  int x;
};
std::vector<LegendSpot> PlaceLegend(const std::vector<std::pair<LegendEntry, std::string>>& entries,
                                    const FrameLayout& layout, TextDrawer* legend) {
  const int left = layout.padding * 2;
  const int right = layout.size - layout.padding * 2;
  const int side = LegendSwatchSide(layout);
  const int swatch_gap = std::max(2, side / 2);
  std::vector<LegendSpot> spots;
  int line = 0, x = left;
  for (const auto& [entry, label] : entries) {
    const int width = SwatchWidth(entry.swatch, side) + swatch_gap + legend->Measure(label);
    if (x > left && x + width > right) ++line, x = left;
    spots.push_back({line, x});
    x += width + side;
  }
  return spots;
}

}  // namespace

Rgba OverlayColour(const FrameSnapshot& frame, const Overlay& overlay) {
  int before = 0;  // overlays of the same kind ahead of this one
  for (const Overlay& other : frame.overlays) {
    if (&other == &overlay) break;
    before += other.kind == overlay.kind;
  }
  auto pick = [before](const auto& colours) { return colours[before % std::size(colours)]; };
  switch (overlay.kind) {
    case OverlayKind::kCells:
      return pick(kCellOverlayColours);
    case OverlayKind::kPaths:
      return pick(kPathOverlayColours);
    case OverlayKind::kDisks:
      return pick(kDiskOverlayColours);
  }
  return pick(kCellOverlayColours);
}

Rgba OutcomeColour(const std::string& outcome) {
  if (outcome == "reached") return kReachedColour;
  if (outcome == "crashed" || outcome == "invalid") return kCrashedColour;  // both failures
  if (outcome == "timeout") return kTimeoutColour;
  return kTextColour;
}

void DrawLabels(const FrameSnapshot& frame, const FrameLayout& layout, TextDrawer* title,
                TextDrawer* legend, Image* image) {
  // First line: key/value pairs on the left, the outcome on the right.
  const int left = layout.padding * 2;
  const int right = layout.size - layout.padding * 2;
  const int title_baseline = layout.padding + title->ascender();
  const std::string pairs[][2] = {
      {"world ", frame.world_name.empty() ? "-" : frame.world_name},
      {"planner ", frame.planner_name.empty() ? "-" : frame.planner_name},
      {"run ", std::to_string(frame.run)},
      {"iteration ", std::to_string(frame.tick)},
  };
  const int gap = title->Measure("    ");
  int x = left;
  for (const auto& pair : pairs) {
    x = title->Draw(pair[0], x, title_baseline, kLabelKeyColour, image);
    x = title->Draw(pair[1], x, title_baseline, kTextColour, image) + gap;
  }
  const std::string outcome = frame.outcome.empty() ? "running" : frame.outcome;
  title->Draw(outcome, std::max(x, right - title->Measure(outcome)), title_baseline,
              OutcomeColour(outcome), image);

  // Then the legend, on as many lines as LegendLines counts.
  const int first_baseline =
      title_baseline + (title->line_height() - title->ascender()) + layout.padding + legend->ascender();
  const int side = LegendSwatchSide(layout);
  const int swatch_gap = std::max(2, side / 2);
  const auto legend_entries = LegendOf(frame);
  const std::vector<LegendSpot> spots = PlaceLegend(legend_entries, layout, legend);
  for (size_t i = 0; i < legend_entries.size(); ++i) {
    const auto& [entry, label] = legend_entries[i];
    const int baseline = first_baseline + spots[i].line * (legend->line_height() + layout.padding / 2);
    const int x_label = spots[i].x + DrawSwatch(entry.swatch, entry.colour, spots[i].x, baseline - side, side, image);
    legend->Draw(label, x_label + swatch_gap, baseline, kTextColour, image);
  }
}

int LegendLines(const FrameSnapshot& frame, const FrameLayout& layout, TextDrawer* legend) {
  // Counted with the longer of each common entry's labels (the final frame's
  // or the others'), so that every frame of a run, and of its GIF, has one
  // layout.
  std::vector<std::pair<LegendEntry, std::string>> widest = LegendOf(frame);
  for (size_t i = 0; i < std::size(kCommonLegend); ++i)
    if (kCommonLegend[i].final_label != nullptr &&
        legend->Measure(kCommonLegend[i].final_label) > legend->Measure(widest[i].second))
      widest[i].second = kCommonLegend[i].final_label;
  const std::vector<LegendSpot> spots = PlaceLegend(widest, layout, legend);
  return spots.empty() ? 1 : spots.back().line + 1;
}

std::vector<std::string> FrameLegend(const FrameSnapshot& frame) {
  std::vector<std::string> labels;
  for (const auto& entry : LegendOf(frame)) labels.push_back(entry.second);
  return labels;
}

}  // namespace dynav
