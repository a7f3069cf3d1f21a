mod pending {}
