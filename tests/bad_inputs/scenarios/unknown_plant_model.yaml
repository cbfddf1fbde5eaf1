# A plant model name that does not exist.
extends: ../../../configs/standin_7mg.yaml
plant: {model: emtp}
