/* Negative control for embedded/check-no-float.sh: code that slipped floating point in, as a core
 * source file might by accident. `make cross` compiles it exactly as the core and fails unless the
 * check flags it: a double literal (soft-float helpers on every target here, even the M4F, whose
 * FPU is single precision). */
int lux_negative_scale(int x);
int lux_negative_scale(int x)
{
    return (int)(x * 0.9);
}
