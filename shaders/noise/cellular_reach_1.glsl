// cellular_reach_1: cellular3 searches 1 cell around p's cell on each axis (27 cells).
int cellular_reach_1() {
    return 1;
}
