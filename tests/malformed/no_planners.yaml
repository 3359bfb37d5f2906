# expect: :2:11: error: planners: lists no planner
planners: {}
