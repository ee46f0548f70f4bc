// `mirsplan bench ...`: the benchmarks, built apart from the everyday
// commands (the mirsplan_bench library of this folder, with the plain-libccd
// baseline of bench pd); the mirsplan command hands `bench` to run_bench.
#pragma once

#include "clients/cli/commands.h"

namespace mirsplan::cli {

// mirsplan bench table1 | optimum | pd | evaluate | replan | ingest | ports.
int run_bench(Arguments& args);

}  // namespace mirsplan::cli
