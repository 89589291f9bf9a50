# The include direction of the libraries and of their rooms (no library needed: it reads the tree).
rcdpr_add_test(include_layers_test include_layers_test.cc rcdpr_test_systems)
