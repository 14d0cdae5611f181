// An included file with a planted error on line 4.
float brokenHelper(float x) {
  float y = x * 2.0;
  return y + undeclaredThing;
}
