// `vmbeam sweep`: a parameter study, its cases run in parallel (and under MPI across ranks).
#pragma once

namespace vmbeam::app {

/// The whole `vmbeam sweep STUDY [-o DIR] [-j N] [--set key=value]... [--json]` command, from
/// main's argc and argv (argv[1] is "sweep"); it parses its own options. Returns the exit status:
/// 0 every case done, 1 some case failed (study.csv lists them), 2 bad study or options (nothing
/// written), 130 or 143 interrupted.
int sweep_main(int argc, char** argv);

}  // namespace vmbeam::app
