extends: emt_base.yaml
faults:
  - {short: {bus: "6000", phases: ag}, at_s: 8.0, until_s: 8.1}
