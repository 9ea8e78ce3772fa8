// tg_cellular_keep: for cellular3, keeps the two smallest distances seen, d1 <= d2, and
// the offset o of the cell that d1 came from.
void tg_cellular_keep(float d, ivec3 o, inout float d1, inout float d2, inout ivec3 nearest) {
    if (d < d1) {
        d2 = d1;
        d1 = d;
        nearest = o;
    } else if (d < d2) {
        d2 = d;
    }
}
