primitives: []
