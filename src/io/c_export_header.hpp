// SPDX-License-Identifier: BSD-3-Clause
// NAME.h of `fis export --format c` (c_export.cpp writes NAME.c): what the system is, how its
// inputs are scaled by the signals they read, the law around it and the entries' declarations.
#pragma once

#include <string>

#include "rrr/io/c_export.hpp"

namespace rrr::c_code {

/// The header of the C files c_controller writes: params is the inputs' parameter list of
/// NAME_u_hat, tau whether NAME_tau is written, libm whether NAME.c calls <math.h>.
std::string header_text(const InferenceSystem& fis, const CExportLaw& law, const std::string& name,
                        const std::string& params, bool tau, bool libm);

/// A double literal that reads back as exactly v (a ".0" keeps it a floating literal).
std::string literal(double v);
/// Every `from` in s replaced by `to`.
void replace_all(std::string& s, const std::string& from, const std::string& to);
/// s in upper case (ASCII).
std::string upper(std::string s);

}  // namespace rrr::c_code
