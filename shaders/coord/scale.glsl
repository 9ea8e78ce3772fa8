// scale_coords: (p - center) * factor * uniform_factor + center, per axis and overall.
// Scaling the coordinates up repeats the pattern more often (it appears smaller),
// as in Blender's Mapping node, type Point. Range: that of the scaled point.
vec3 scale_coords(vec3 p, vec3 factor, float uniform_factor, vec3 center) {
    return center + (p - center) * factor * uniform_factor;
}
