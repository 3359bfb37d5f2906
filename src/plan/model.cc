// Compiling a world into its Model (include/dynav/model.h). In the plan
// layer: the planners read it through their RunContext, and its tables are
// the plan layer's.
#include "dynav/model.h"

#include <limits>

#include "grid/inflation.h"
#include "plan/space_time_search.h"

namespace dynav {

Model::Model(WorldDef world)
    : world_(std::move(world)),
      static_grid_(world_.arena.width, world_.arena.height),
      free_shortest_distance_(std::numeric_limits<double>::quiet_NaN()) {
  static_grid_.ResetToStatic(world_.arena.blocked);
  InflateStatic(world_.robot.radius, &static_grid_);
}

Model::~Model() = default;

std::shared_ptr<const Model> Model::Compile(WorldDef world, bool space_time) {
  std::shared_ptr<Model> model(new Model(std::move(world)));
  if (space_time) {
    auto search = std::make_unique<SpaceTimeSearch>(model->world_);
    // Filled now, so that copies made by threads at once only read it.
    const std::vector<float>& cost = search->CostToGo();
    const Cell s = model->world_.robot.start;
    model->free_shortest_distance_ = cost[static_cast<size_t>(s.y) * model->world_.arena.width + s.x];
    model->space_time_ = std::move(search);
  }
  return model;
}

}  // namespace dynav
