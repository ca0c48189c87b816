/* A stand-in for bcryptprimitives.dll of Windows 10, which Wine 8.0 lacks although Rust's
 * standard library imports ProcessPrng from it. It draws the bytes from RtlGenRandom
 * (advapi32's SystemFunction036). scripts/wine-tests builds it beside the cross-compiled test
 * executables only: it is never part of an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x7fffffff ? 0x7fffffff : (ULONG)length;
        if (!SystemFunction036(data, n)) {
            return FALSE;
        }
        data += n;
        length -= n;
    }
    return TRUE;
}
