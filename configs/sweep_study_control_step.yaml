# Study (docs/studies.md): where the NMG stops being stable as the primary and secondary
# control step grows from the paper's 11.1 ms to 8 times that, then on to 32 times (each a
# multiple of the 20 us EMT step), to find the limit. The paper (Sec. IV) found its NMG
# unstable after the closings at 22.2 ms.
#   nice -n 10 nmg sweep configs/sweep_study_control_step.yaml --out study_control_step --jobs 2
name: control step
base: ieee123_nmg7_averaged_study.yaml
seeds: 1                # no loss, no jitter: the seed changes nothing
timeout_s: 900
vary:
  time.control_period_ms: [11.1, 22.2, 33.3, 44.4, 55.5, 66.6, 77.7, 88.8, 133.2, 177.6, 266.4, 355.2]
