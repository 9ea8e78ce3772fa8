// animation_time: the animation time in seconds, a parameter of the render (never wall-clock
// time read inside the shader, so renders are deterministic). Range: [0, inf).
float animation_time() {
    return tg_time;
}
