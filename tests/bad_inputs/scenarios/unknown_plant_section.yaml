# The EMT plant's section misspelt.
extends: ../../../configs/standin_7mg.yaml
plant: {model: standin, emtt: {bridge: averaged}}
