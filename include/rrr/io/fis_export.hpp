// The fuzzy controller as a MATLAB/Octave .fis file or a fuzzylite .fll file.
#pragma once

#include <string>

#include "rrr/control/fis.hpp"

namespace rrr {

/// MATLAB's .fis text (Octave's fuzzy-logic-toolkit reads it too). Inputs e_hat, de_hat,
/// output u_hat; numbers in full precision.
std::string fis_text(const Fis& fis, const std::string& name);

/// fuzzylite 6's .fll text; `resolution` is the Centroid defuzzifier's number of cells.
std::string fll_text(const Fis& fis, const std::string& name, int resolution);

}  // namespace rrr
