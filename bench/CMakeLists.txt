# bench: targets are defined here by the layer's owner
