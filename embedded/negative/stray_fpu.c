/* Negative control for the FPU part of embedded/check-no-float.sh: single-precision float code,
 * which on the Cortex-M4F becomes FPU instructions and calls no helper at all, so only the
 * disassembly check (--fpu) can catch it. `make cross` fails unless it does. */
int lux_negative_square(int x);
int lux_negative_square(int x)
{
    float y = (float)x;
    return (int)(y * y);
}
