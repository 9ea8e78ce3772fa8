// rotate_axis_angle: p rotated about the line through `center` along `axis` by
// `angle` degrees, counter-clockwise when the axis points at the viewer
// (right-hand rule), by Rodrigues' rotation formula. A zero axis leaves p unchanged.
// The pattern appears rotated by -angle. Range: |p - center| is preserved.
vec3 rotate_axis_angle(vec3 p, vec3 axis, float angle, vec3 center) {
    float len = length(axis);
    if (len == 0.0) return p;
    vec3 k = axis / len;
    float a = radians(angle);
    float c = cos(a);
    float s = sin(a);
    vec3 q = p - center;
    return center + q * c + cross(k, q) * s + k * dot(k, q) * (1.0 - c);
}
