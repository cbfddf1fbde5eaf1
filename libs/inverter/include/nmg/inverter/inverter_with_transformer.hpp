#pragma once
// Inverter + LCL + step-up transformer between the inverter's own nodes and a feeder
// bus: delta on the LV (480 V) side, grounded wye on the HV (4.16 kV) side, so that the
// single-phase line-to-neutral loads of the MG have a zero-sequence return path (the
// delta carries the circulating zero-sequence current). With the engine's delta_ab
// connection the HV voltages lead the LV voltages by 30 degrees.

#include <string>

#include "nmg/emt/transformer.hpp"
#include "nmg/inverter/grid_forming_inverter.hpp"

namespace nmg::inverter {

struct StepUpTransformerParams {
  double rated_va = 1e6;       ///< same as the inverter (chosen)
  double lv_ll_rms = 480.0;
  double hv_ll_rms = 4160.0;
  double x_pu = 0.0575;        ///< leakage on its rating (chosen: typical 1 MVA pad-mount)
  double r_pu_per_winding = 0.005;  ///< (chosen)
  double x_magnetizing_pu = 0.0;    ///< 0: none (the engine's Gamma form allows it)
};

struct InverterTransformerHandles {
  const InverterHandles* inverter = nullptr;
  emt::Transformer<2>* transformer = nullptr;
  emt::Nodes<3> lv_terminal{};
  emt::Nodes<3> hv_bus{};
};

/// Attaches inv to c under name with its LV terminal on new nodes, and a delta /
/// grounded-wye transformer from there to hv_bus.
InverterTransformerHandles add_inverter_with_transformer(emt::Circuit& c, GridFormingInverter& inv,
                                                         const std::string& name, const emt::Nodes<3>& hv_bus,
                                                         const StepUpTransformerParams& t = {});

/// HV / LV voltage phasor ratio of that transformer at no load: (hv / lv) exp(j 30 deg).
std::complex<double> step_up_ratio(const StepUpTransformerParams& t);

}  // namespace nmg::inverter
