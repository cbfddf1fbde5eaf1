# Raw waveforms asked of a bus the feeder does not have (the second entry).
extends: emt_base.yaml
plant:
  emt:
    waveforms: {nodes: ["13", "1300"]}
