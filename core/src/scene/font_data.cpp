// DejaVu Sans (Debian's fonts-dejavu-core; free to embed and redistribute, see its copyright
// file), linked in as bytes so that text looks the same wherever the library runs.
#ifndef HYPOSCOPE_FONT_FILE
#error "HYPOSCOPE_FONT_FILE must name the TrueType file to embed (core/CMakeLists.txt)"
#endif

__asm__(".section .rodata\n"
        ".balign 16\n"
        ".global hyposcope_font_begin\n"
        "hyposcope_font_begin:\n"
        ".incbin \"" HYPOSCOPE_FONT_FILE "\"\n"
        ".global hyposcope_font_end\n"
        "hyposcope_font_end:\n"
        ".byte 0\n"
        ".previous\n");
