extends: emt_base.yaml
faults:
  - {short: {bus: "11", phases: bg}, at_s: 8.0, until_s: 8.1}
