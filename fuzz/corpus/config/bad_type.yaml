plant: {a_v: abc}
