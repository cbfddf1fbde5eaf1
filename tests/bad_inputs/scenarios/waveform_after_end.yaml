# Raw waveforms asked from 12 s of a 10 s run: nothing would be recorded.
extends: emt_base.yaml
plant:
  emt:
    waveforms: {nodes: ["13"], from_s: 12.0}
