// Kept hard cases (oracle/cases/*.txt, the trace input format with '#' lines saying why)
// as gate rays: each case ray in both conventions, both precisions and levels 0, 3 and 7.
#pragma once

#include <string>
#include <vector>

#include "gate_corpus.hpp"

namespace celldda::gate {

/// The rays of every case file among `paths` (files, or folders whose *.txt files are read).
/// On a file that cannot be read or a line that is not a ray, returns false with `error` set.
bool load_case_rays(const std::vector<std::string>& paths, std::vector<CorpusRay>& rays, std::string& error);

}  // namespace celldda::gate
