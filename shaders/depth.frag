// The clustered renderer's depth pre-pass (docs/clustered.md#depth-bounds): forward.vert's
// positions, no colour. Each tile's nearest and farthest depth then bound its clusters.
void main() {}
