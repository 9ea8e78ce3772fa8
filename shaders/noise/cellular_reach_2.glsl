// cellular_reach_2: cellular3 searches 2 cells around p's cell on each axis (125
// cells): Manhattan distances are long enough to reach past the 27 nearest.
int cellular_reach_2() {
    return 2;
}
