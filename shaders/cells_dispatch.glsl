// Linear invocation index of a 1-D workload spread over a 2-D grid of workgroups: the host
// splits large counts over y because each dimension is capped at 65535 workgroups.
uint linearInvocationIndex() {
  return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x);
}
