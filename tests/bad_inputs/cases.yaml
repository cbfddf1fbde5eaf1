# The bad-input corpus. tests/integration/bad_input_corpus_test.cpp runs `nmg validate FILE`
# and `nmg run FILE --out DIR` on each case's file (relative to this folder) and expects exit
# code 2, no process started (no DIR/processes.json), and stderr holding the file's path and
# every `expect` text: the field (or, for a feeder, its file and line) and the problem.
# scenarios/ are small variants (`extends`) of the shipped scenarios; feeders/ are broken
# OpenDSS files, each read through the EMT scenario (scenarios/feeder_*.yaml) that names it.

# The bases of the cases: they must pass, so that each case fails for its own change only.
valid: [scenarios/emt_base.yaml, ../../configs/standin_7mg.yaml, ../../configs/ieee34_nmg4_averaged.yaml]

cases:
  # Files
  - {name: MissingScenarioFile, file: scenarios/no_such_scenario.yaml, absent: true,
     expect: ["(file)", "does not exist"]}
  - {name: ScenarioIsAFolder, file: feeders, expect: ["(file)", "is a folder, not a file"]}
  - {name: MissingBaseScenario, file: scenarios/missing_base.yaml,
     expect: ["extends", "standin_7mg_old.yaml does not exist"]}
  - {name: YamlSyntaxError, file: scenarios/yaml_syntax.yaml, expect: ["line 4", "YAML syntax"]}
  - {name: MissingFeederFile, file: scenarios/missing_feeder.yaml,
     expect: ["plant.emt.feeder (line 5)", "scenarios/configs/ieee123/IEEE123Master.dss' does not exist"]}
  - {name: MissingFastDdsProfiles, file: scenarios/missing_profiles_xml.yaml,
     expect: ["dds.profiles_xml", "/nonexistent/nmg_profiles.xml' does not exist"]}

  # Missing, unknown and mistyped fields
  - {name: MissingBreakerSide, file: scenarios/missing_breaker_side.yaml,
     expect: ["breakers[1].mg_b", "is required but missing"]}
  - {name: EmptyRequiredField, file: scenarios/empty_name.yaml, expect: ["name: is required but missing"]}
  - {name: UnknownField, file: scenarios/unknown_field.yaml,
     expect: ["time.control_period (line 4)", "unknown field", "control_period_ms"]}
  - {name: MisspeltIbrField, file: scenarios/misspelt_ibr_field.yaml,
     expect: ["ibrs[0].rating_kw (line 4)", "unknown field", "rating_kva"]}
  - {name: TextForANumber, file: scenarios/wrong_type_duration.yaml,
     expect: ["time.duration_s (line 4)", "must be a number, not 'ten'"]}
  - {name: MappingForAList, file: scenarios/wrong_type_list.yaml, expect: ["microgrids (line 3)", "must be a list"]}
  # fuzz_scenario's find: yaml-cpp's own exception got out (exit 1, "error: bad conversion")
  - {name: MappingForAFieldName, file: scenarios/field_name_not_a_word.yaml,
     expect: ["ibrs[1] (line 5)", "a field name must be a plain word"]}
  - {name: UnknownPlantModel, file: scenarios/unknown_plant_model.yaml,
     expect: ["plant.model (line 3)", "must be standin or emt, not 'emtp'"]}
  - {name: UnknownAgentModel, file: scenarios/unknown_agent_model.yaml,
     expect: ["agents.model (line 3)", "must be standin or paper, not 'papers'"]}
  - {name: UnknownAgentSection, file: scenarios/unknown_agent_section.yaml,
     expect: ["agents.papr (line 3)", "unknown field", "paper"]}
  - {name: UnknownPlantSection, file: scenarios/unknown_plant_section.yaml,
     expect: ["plant.emtt (line 3)", "unknown field", "emt"]}
  - {name: UnknownBridgeModel, file: scenarios/unknown_bridge.yaml,
     expect: ["plant.emt.bridge (line 5)", "must be averaged or switching, not 'average'"]}
  - {name: UnknownSwitchingDamping, file: scenarios/unknown_switching_damping.yaml,
     expect: ["plant.emt.switching_damping (line 5)", "must be critical_damping_adjustment or none, not 'cda'"]}

  # Wrong units and values out of range
  - {name: LossInPercent, file: scenarios/loss_in_percent.yaml,
     expect: ["communication.agent_link.loss (line 4)", "must be between 0 and 1"]}
  - {name: NegativeLatency, file: scenarios/negative_latency.yaml,
     expect: ["communication.links[0].latency_ms (line 5)", "must be at least 0"]}
  - {name: RatingInVaNotKva, file: scenarios/rating_in_va.yaml,
     expect: ["ibrs[0].rating_kva (line 4)", "must be between 0.001 and 1000000"]}
  - {name: LeaseInSecondsNotMs, file: scenarios/lease_in_seconds.yaml,
     expect: ["dds.lease_ms (line 4)", "must be at least 10"]}
  - {name: HeartbeatSlowerThanHalfTheLease, file: scenarios/heartbeat_too_slow.yaml,
     expect: ["dds.heartbeat_ms (line 3)", "at most half of lease_ms"]}
  - {name: DomainIdOutOfRange, file: scenarios/domain_out_of_range.yaml,
     expect: ["dds.domain_id (line 3)", "between 0 and 232"]}
  - {name: ZeroControlPeriod, file: scenarios/zero_control_period.yaml,
     expect: ["time.control_period_ms (line 4)", "must be at least 0.001"]}
  - {name: RunShorterThanOneControlPeriod, file: scenarios/duration_shorter_than_period.yaml,
     expect: ["time.duration_s", "at least one control period"]}
  - {name: EmtStepDoesNotDivideTheControlPeriod, file: scenarios/emt_step_not_dividing.yaml,
     expect: ["time.emt_step_us (line 4)", "must divide the control period exactly"]}
  - {name: OutageEndsBeforeItStarts, file: scenarios/outage_ends_before_start.yaml,
     expect: ["communication.relay_link.outages_s[0] (line 4)", "end must be after start"]}
  - {name: RegulatorTapOutOfRange, file: scenarios/regulator_tap_out_of_range.yaml,
     expect: ["plant.emt.regulator_taps", "creg1a", "step 40 is outside"]}

  # Topology: ids, microgrids, breakers, the communication graph
  - {name: DuplicateIbrId, file: scenarios/duplicate_ibr_id.yaml, expect: ["ibrs[3].id", "duplicate id 3"]}
  - {name: DuplicateMicrogridId, file: scenarios/duplicate_microgrid_id.yaml,
     expect: ["microgrids[2].id", "duplicate id 2"]}
  - {name: UnknownMicrogrid, file: scenarios/unknown_microgrid.yaml,
     expect: ["breakers[0].mg_b", "unknown microgrid 8"]}
  - {name: MicrogridWithoutIbr, file: scenarios/microgrid_without_ibr.yaml,
     expect: ["microgrids", "microgrid 8 has no IBR"]}
  - {name: BreakerWithinOneMicrogrid, file: scenarios/breaker_within_one_mg.yaml,
     expect: ["breakers[1]", "mg_a and mg_b must differ"]}
  - {name: DisconnectedCommunicationGraph, file: scenarios/disconnected_graph.yaml,
     expect: ["communication", "not connected", "IBR 4 cannot reach IBR 1"]}
  - {name: LinkOverrideBetweenNonNeighbours, file: scenarios/link_between_strangers.yaml,
     expect: ["communication.links[0]", "IBRs 1 and 7 are not communication neighbours"]}
  - {name: PaperAgentWithoutSetpoints, file: scenarios/paper_agent_without_setpoint.yaml,
     expect: ["ibrs", "IBR 4 needs p_star_kw and q_star_kvar"]}

  # Paper agent parameters that would silently break the scheme
  - {name: ConsensusAgeLimitWithinTcom, file: scenarios/consensus_age_within_tcom.yaml,
     expect: ["agents.paper.consensus_max_age_ms", "must exceed T_com", "1000 ms", "is 900 ms"]}
  - {name: FStarOtherThanThePlantsNominal, file: scenarios/f_star_not_plant_nominal.yaml,
     expect: ["agents.paper.droop.f_star_hz", "is 50", "built for 60", "plant's nominal frequency"]}
  - {name: NegativeDapiGain, file: scenarios/negative_dapi_gain.yaml, expect: ["agents.paper.dapi.xi", "must be between 0 and 1000"]}
  - {name: DapiGainPastItsRange, file: scenarios/dapi_gain_unit_slip.yaml, expect: ["agents.paper.dapi.b_gain_v", "must be between 0 and 1000"]}
  - {name: UnknownQRatioBase, file: scenarios/unknown_q_ratio_base.yaml,
     expect: ["agents.paper.dapi.q_ratio_base", "must be connected_share or rated, not 'islanded'"]}

  # Inverter buses
  - {name: WaveformOfUnknownBus, file: scenarios/waveform_unknown_bus.yaml,
     expect: ["plant.emt.waveforms.nodes[1]", "no bus '1300' in the plant's circuit"]}
  - {name: WaveformOfPhaseFour, file: scenarios/waveform_bad_phase.yaml,
     expect: ["plant.emt.waveforms.nodes[0]", "the phase after the dot must be 1, 2 or 3"]}
  - {name: WaveformAfterTheRunsEnd, file: scenarios/waveform_after_end.yaml,
     expect: ["plant.emt.waveforms.from_s (line 5)", "after the run's end", "nothing would be recorded"]}
  - {name: WaveformNodeListedTwice, file: scenarios/waveform_node_twice.yaml,
     expect: ["plant.emt.waveforms.nodes[1]", "node 13.1 is listed twice"]}
  - {name: ShortAtUnknownBus, file: scenarios/short_unknown_bus.yaml,
     expect: ["faults[0].short", "bus '6000' is not in the feeder"]}
  - {name: ShortOnAPhaseTheBusLacks, file: scenarios/short_missing_phase.yaml,
     expect: ["faults[0].short", "bus 11 has no phase b in the feeder"]}
  - {name: ShortWithoutACircuit, file: scenarios/short_on_standin.yaml,
     expect: ["faults[0].short", "needs plant.model: emt"]}
  - {name: FaultPointAtUnknownBus, file: scenarios/fault_point_unknown_bus.yaml,
     expect: ["fault_points[1]", "bus '6000' is not in the feeder"]}
  - {name: FaultPointWithoutACircuit, file: scenarios/fault_point_on_standin.yaml,
     expect: ["fault_points", "needs plant.model: emt"]}
  - {name: FaultPointDeclaredTwice, file: scenarios/fault_point_twice.yaml,
     expect: ["fault_points[1] (line 3)", "bus 60 is declared twice"]}
  - {name: FalsifyUnknownField, file: scenarios/falsify_unknown_field.yaml,
     expect: ["faults[0].field (line 4)", "'omega_secondary_rad_s' is not a consensus field", "omega_secondary,"]}
  - {name: FalsifyEndsBeforeItStarts, file: scenarios/falsify_ends_before_start.yaml,
     expect: ["faults[0].until_s (line 4)", "must be after at_s"]}
  - {name: FalsifyARelay, file: scenarios/falsify_relay.yaml,
     expect: ["faults[0].falsify (line 4)", "only an agent sends consensus samples"]}
  - {name: ReplayRecordedAfterTheAttackStarts, file: scenarios/replay_from_after_start.yaml,
     expect: ["faults[0].replay_from_s (line 4)", "must be before at_s"]}

  # Feeders (OpenDSS): the file and line of the problem
  - {name: TruncatedFeederMidLine, file: scenarios/feeder_truncated.yaml,
     expect: ["plant.emt.feeder", "feeders/truncated_master.dss:16", "positional value 'LineCo'"]}
  - {name: TruncatedFeederInsideABracket, file: scenarios/feeder_truncated_bracket.yaml,
     expect: ["plant.emt.feeder", "feeders/truncated_bracket.dss:6", "unterminated '['"]}
  - {name: FeederWithUnsupportedElement, file: scenarios/feeder_unsupported_element.yaml,
     expect: ["plant.emt.feeder", "feeders/pv_system.dss:4", "element class 'pvsystem' not supported"]}
  - {name: FeederWithUnsupportedProperty, file: scenarios/feeder_unsupported_property.yaml,
     expect: ["plant.emt.feeder", "feeders/load_kva.dss:4", "property 'kva'", "not supported"]}
  - {name: FeederWithUndefinedLineCode, file: scenarios/feeder_undefined_linecode.yaml,
     expect: ["plant.emt.feeder", "feeders/undefined_linecode.dss:3", "LineCode '1x' is not defined"]}

  # The NMG layout file (docs/feeder.md, "The NMG layout"): each problem at the layout's field,
  # the file named with the scenario it is the layout of
  - {name: MissingLayoutFile, file: scenarios/layout_missing.yaml,
     expect: ["layout (line 3)", "layouts/no_such_layout.yaml' does not exist"]}
  - {name: ScenarioRestatesAnIbrsBus, file: scenarios/ibr_restates_layout.yaml,
     expect: ["ibrs[0].bus (line 4)", "is the layout's"]}
  - {name: ScenarioRestatesTheBreakers, file: scenarios/breakers_restate_layout.yaml,
     expect: ["breakers (line 4)", "is the layout's"]}
  - {name: IbrBeyondTheLayout, file: scenarios/ibr_beyond_layout.yaml,
     expect: ["ibrs[0].id (line 4)", "the layout has IBRs 1..7"]}
  - {name: LayoutMisspeltInverterField, file: scenarios/layout_misspelt_inverter_field.yaml,
     expect: ["layouts/misspelt_inverter_field.yaml (extends", "(the layout of", "microgrids[0].inverter.buss (line 6)", "unknown field"]}
  - {name: LayoutInverterOnUnknownBus, file: scenarios/layout_inverter_unknown_bus.yaml,
     expect: ["layouts/inverter_unknown_bus.yaml", "microgrids[6].inverter.bus (line 24)",
              "PCC bus 1055 is not a bus of the feeder"]}
  - {name: LayoutInverterOnBusWithoutThreePhases, file: scenarios/layout_inverter_single_phase_bus.yaml,
     expect: ["microgrids[0].inverter.bus (line 6)", "PCC bus 12 has no phase 1", "an inverter needs all three"]}
  - {name: LayoutInverterInAnotherMicrogrid, file: scenarios/layout_inverter_in_other_mg.yaml,
     expect: ["microgrids[1].inverter.bus (line 9)", "microgrid mg2: PCC bus 8 is not one of its buses"]}
  - {name: LayoutUnequalInverterRatings, file: scenarios/layout_unequal_ratings.yaml,
     expect: ["microgrids[2].inverter.rating_kva (line 12)", "all ratings must be equal"]}
  - {name: LayoutBusInTwoMicrogrids, file: scenarios/layout_bus_in_two_mgs.yaml,
     expect: ["microgrids[1].buses[18] (line 8)", "bus 7: in both microgrid mg1 and microgrid mg2"]}
  - {name: LayoutBusInNoMicrogrid, file: scenarios/layout_bus_in_no_mg.yaml,
     expect: ["microgrids (line 4)", "bus 34: in no microgrid"]}
  - {name: LayoutBreakerOnTheWrongSwitch, file: scenarios/layout_breaker_on_wrong_switch.yaml,
     expect: ["breakers[1].switch_line (line 5)", "breaker 13-152: line.sw4 joins 60 and 160, not 13 and 152"]}
  - {name: LayoutBreakerWithinOneMicrogrid, file: scenarios/layout_breaker_within_one_mg.yaml,
     expect: ["breakers[0].mg_b (line 4)", "a breaker joins two different microgrids, not mg1 to itself"]}
  - {name: LayoutBreakerToAnUnknownMicrogrid, file: scenarios/layout_breaker_unknown_mg.yaml,
     expect: ["breakers[0].mg_b (line 4)", "'mg8' is not one of the layout's microgrids"]}
  - {name: LayoutBreakerOnAnUnknownLine, file: scenarios/layout_breaker_on_unknown_line.yaml,
     expect: ["breakers[0].series_on_line (line 4)", "line 'l999' to put it in series with is not in the feeder"]}
  - {name: LayoutBreakerSideInAnotherMicrogrid, file: scenarios/layout_breaker_side_in_other_mg.yaml,
     expect: ["breakers[0].bus_b (line 4)", "breaker 13-18: bus 18 is in microgrid mg2, not in mg3"]}
  - {name: LayoutDisconnectedCommunicationGraph, file: scenarios/layout_disconnected_graph.yaml,
     expect: ["communication.edges (line 5)", "not connected", "mg7 cannot reach mg1"]}
  - {name: LayoutTransformerVoltageOffItsBus, file: scenarios/layout_transformer_voltage_off.yaml,
     expect: ["microgrids[3].inverter.transformer.hv_kv (line 15)",
              "microgrid mg4: transformer hv_kv 24.9 kV is not the 4.16 kV base of its PCC bus 64"]}
  - {name: LayoutNewGridSwitchAwayFromTheSubstation, file: scenarios/layout_grid_switch_not_at_substation.yaml,
     expect: ["grid_switch.at_bus", "grid switch sw_grid: bus 802 is not a substation bus"]}
  - {name: LayoutNewGridSwitchOnAnUnknownLine, file: scenarios/layout_grid_switch_on_unknown_line.yaml,
     expect: ["grid_switch.series_on_line", "line 'l999' to put it in series with is not in the feeder"]}
