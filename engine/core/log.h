// Logging: spdlog, one "periskin" logger writing to stderr.
#pragma once

#include <spdlog/spdlog.h>

namespace periskin::core {

/// The process-wide logger (created on first use, level from PERISKIN_LOG or "info").
spdlog::logger& log();

}  // namespace periskin::core
