// Everything needed to build a scene, plan a trajectory through it and
// evaluate one (link mirsplan::core). The synthetic abdomen generator
// (<mirsplan/synthetic_scene.h>, mirsplan::synthetic) and the thread pool
// (<mirsplan/thread_pool.h>, mirsplan::thread_pool) are separate.
#pragma once

#include <mirsplan/bezier.h>
#include <mirsplan/cancellation.h>
#include <mirsplan/cost.h>
#include <mirsplan/fidelity.h>
#include <mirsplan/geometry.h>
#include <mirsplan/objective.h>
#include <mirsplan/optimizer.h>
#include <mirsplan/penetration.h>
#include <mirsplan/planner.h>
#include <mirsplan/port_search.h>
#include <mirsplan/probe.h>
#include <mirsplan/run_control.h>
#include <mirsplan/scene.h>
#include <mirsplan/surface_distance.h>
#include <mirsplan/surface_sampling.h>
#include <mirsplan/task_runner.h>
#include <mirsplan/version.h>
