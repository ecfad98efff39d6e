// `powi`: x^n for a whole exponent n by binary powering: the squarings of x, multiplied in
// where n has a bit set, and no transcendental; for any whole n from 1 to 65536, where
// `squaring` takes powers of two only. HALFWAY_SPEC_POWI is n (the host checks it is whole).
// The loop's bound is a constant and n is one, so the compiler unrolls it and folds the
// bit tests away.
float wholePower(float x) {
    float result = 1.0;
    float base = x;
    int n = HALFWAY_SPEC_POWI;
    for (int i = 0; i < 17; i++) {
        if (n - 2 * (n / 2) == 1) {
            result = result * base;
        }
        n = n / 2;
        base = base * base;
    }
    return result;
}
#define SPECULAR_POWER(x, s) wholePower(x)
