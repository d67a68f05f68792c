#version 450 core
// vitrail: the sun maps write depth only (gpu/interior_pass.h).
void main() {}
