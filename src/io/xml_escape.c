/*
 * xml_escape.c — the one XML escaper (xml_escape.h).
 */
#include "io/xml_escape.h"

void f16di_xml_escape(FILE *fp, const char *s, int in_attribute)
{
    if (!s)
        return;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '<':
            fputs("&lt;", fp);
            break;
        case '>':
            fputs("&gt;", fp);
            break;
        case '&':
            fputs("&amp;", fp);
            break;
        case '"':
            fputs("&quot;", fp);
            break;
        case '\'':
            fputs("&apos;", fp);
            break;
        case '\r':
            fputs("&#13;", fp);
            break;
        case '\n':
            in_attribute ? fputs("&#10;", fp) : fputc('\n', fp);
            break;
        case '\t':
            in_attribute ? fputs("&#9;", fp) : fputc('\t', fp);
            break;
        default:
            if (*p < 0x20)
                fprintf(fp, "\\x%02X", *p);
            else
                fputc(*p, fp);
        }
    }
}
