// Shared by the fragment shaders: window depth <-> eye depth, and the depth
// comparisons of the hidden pass and of depth peeling.
uniform float u_near;
uniform float u_far;
uniform int u_ortho;

float eye_depth(float window_z) {
  float z = 2.0 * window_z - 1.0;
  if (u_ortho == 1) return 0.5 * ((u_far - u_near) * z + (u_far + u_near));
  return 2.0 * u_near * u_far / (u_far + u_near - z * (u_far - u_near));
}

float window_depth(float eye_d) {
  float z;
  if (u_ortho == 1) z = (2.0 * eye_d - (u_far + u_near)) / (u_far - u_near);
  else z = (u_far + u_near - 2.0 * u_near * u_far / eye_d) / (u_far - u_near);
  return 0.5 * z + 0.5;
}
