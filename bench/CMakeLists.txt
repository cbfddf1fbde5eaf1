# filled in by the backbone
