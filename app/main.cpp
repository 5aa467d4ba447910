#include <cstdio>
int main() { std::puts("riser-dsmc (under construction)"); return 0; }
