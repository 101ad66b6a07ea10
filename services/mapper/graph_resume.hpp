#pragma once
// Resuming from a saved graph: what it would take in memory, counted before anything is drawn.
#include <string>

#include "graph_file.hpp"
#include "mapper_config.hpp"

namespace slamnav::mapper {

// How a submap's scans are drawn: matched against, never cleared.
MapConfig submap_drawing(MapConfig how);

// Throws std::runtime_error naming `path` (the file `saved` came from) when resuming `saved`
// with `config` would take more memory than a graph of the file's size needs.
void check_resume_fits(const SavedGraph& saved, const MapperConfig& config,
                       const std::string& path);

}  // namespace slamnav::mapper
