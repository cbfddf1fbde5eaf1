# Node 13.1 asked twice: as part of bus 13 and on its own.
extends: emt_base.yaml
plant:
  emt:
    waveforms: {nodes: ["13", "13.1"]}
