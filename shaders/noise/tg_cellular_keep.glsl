// tg_cellular_keep: for cellular3, keeps the two smallest distances seen, d1 <= d2.
void tg_cellular_keep(float d, inout float d1, inout float d2) {
    if (d < d1) {
        d2 = d1;
        d1 = d;
    } else if (d < d2) {
        d2 = d;
    }
}
