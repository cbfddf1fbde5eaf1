// The current one piece of a load draws at the voltage across it, by the load's OpenDSS model
// (1-8) and voltage band, as OpenDSS's Load.pas computes it (TLoadObj.DoConstantPQLoad ...
// DoZIPVModel; cited in docs/network.md). Pure function: the power flow and the tests use it.
#pragma once

#include "nmg/network/network.hpp"

#include <complex>

namespace nmg::powerflow {

// `s_nominal_va`: the piece's P + jQ at `v_base_v`, the rated voltage across the piece
// (OpenDSS's VBase: kV for delta and 1-phase, kV/sqrt(3) for 2-3 phase wye). `v`: the voltage
// across the piece. Returns the current into the piece from its first node.
std::complex<double> load_piece_current(const network::Load& load, std::complex<double> s_nominal_va,
                                        double v_base_v, std::complex<double> v);

}  // namespace nmg::powerflow
