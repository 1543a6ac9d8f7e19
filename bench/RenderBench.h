#pragma once
// What the rendering benchmarks share (bench_render.cpp, bench_shadows.cpp).
#include <QString>

#include <memory>

#include "core/Dataset.h"

namespace fivrs::bench {

// The real FIVRS anatomy (../shared/data/fivrs-ear3-171) when it is there, else the demo at a
// similar size; *name says which.
std::shared_ptr<const Dataset> realAnatomyOrDemo(QString* name);

}  // namespace fivrs::bench
