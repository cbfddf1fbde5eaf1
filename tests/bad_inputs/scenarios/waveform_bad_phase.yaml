# Raw waveforms of phase 4 of bus 13.
extends: emt_base.yaml
plant:
  emt:
    waveforms: {nodes: ["13.4"]}
