/*
 * xmlcheck.c — a small XML well-formedness checker for the CLI tests (no
 * xmllint on a fresh Debian): balanced and properly nested elements, one
 * root, quoted attributes without '<', known or numeric entities, comments,
 * processing instructions. Prints "ELEMENT COUNT" per element name on
 * success (exit 0); on the first error prints "file:line: reason" (exit 1).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DEPTH 256
#define MAX_NAMES 256

static char names[MAX_NAMES][64];
static long counts[MAX_NAMES];
static int n_names;

static void count(const char *name)
{
    for (int i = 0; i < n_names; i++)
        if (strcmp(names[i], name) == 0) {
            counts[i]++;
            return;
        }
    if (n_names < MAX_NAMES) {
        snprintf(names[n_names], sizeof names[0], "%s", name);
        counts[n_names++] = 1;
    }
}

static const char *file;
static const char *text;
static int fail(const char *p, const char *why)
{
    int line = 1;
    for (const char *q = text; q < p; q++)
        line += *q == '\n';
    fprintf(stderr, "%s:%d: %s\n", file, line, why);
    exit(1);
}

static int is_name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':' || (unsigned char)c >= 0x80;
}

static const char *entity(const char *p)
{
    /* p at '&' */
    static const char *const known[] = {"&lt;", "&gt;", "&amp;", "&quot;", "&apos;"};
    for (int i = 0; i < 5; i++)
        if (strncmp(p, known[i], strlen(known[i])) == 0)
            return p + strlen(known[i]);
    if (p[1] == '#') {
        const char *q = p + 2;
        if (*q == 'x')
            q++;
        const char *d = q;
        while ((*q >= '0' && *q <= '9') || (*q >= 'a' && *q <= 'f') || (*q >= 'A' && *q <= 'F'))
            q++;
        if (q > d && *q == ';')
            return q + 1;
    }
    return fail(p, "bad entity reference"), NULL;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: xmlcheck FILE\n");
        return 2;
    }
    file = argv[1];
    FILE *fp = fopen(file, "rb");
    if (!fp) {
        perror(file);
        return 1;
    }
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    size_t n;
    while (buf && (n = fread(buf + len, 1, cap - len - 1, fp)) > 0) {
        len += n;
        if (cap - len < 2)
            buf = realloc(buf, cap *= 2);
    }
    fclose(fp);
    if (!buf)
        return 1;
    buf[len] = '\0';
    text = buf;
    char stack[MAX_DEPTH][64];
    int depth = 0, roots = 0;
    const char *p = buf;
    while (*p) {
        if (*p == '<') {
            if (strncmp(p, "<?", 2) == 0) {
                const char *e = strstr(p, "?>");
                if (!e)
                    fail(p, "unterminated processing instruction");
                p = e + 2;
            } else if (strncmp(p, "<!--", 4) == 0) {
                const char *e = strstr(p + 4, "-->");
                if (!e)
                    fail(p, "unterminated comment");
                p = e + 3;
            } else if (p[1] == '/') {
                const char *s = p + 2, *q = s;
                while (is_name_char(*q))
                    q++;
                size_t nl = (size_t)(q - s);
                while (*q == ' ' || *q == '\n' || *q == '\t' || *q == '\r')
                    q++;
                if (*q != '>')
                    fail(p, "bad end tag");
                if (depth == 0 || strlen(stack[depth - 1]) != nl ||
                    strncmp(stack[depth - 1], s, nl) != 0)
                    fail(p, "end tag does not match the open element");
                depth--;
                p = q + 1;
            } else {
                const char *s = p + 1, *q = s;
                while (is_name_char(*q))
                    q++;
                if (q == s)
                    fail(p, "'<' not starting a tag");
                char name[64];
                snprintf(name, sizeof name, "%.*s", (int)(q - s), s);
                if (depth == 0 && roots++ > 0)
                    fail(p, "more than one root element");
                for (;;) {
                    while (*q == ' ' || *q == '\n' || *q == '\t' || *q == '\r')
                        q++;
                    if (*q == '>' || (q[0] == '/' && q[1] == '>'))
                        break;
                    const char *a = q;
                    while (is_name_char(*q))
                        q++;
                    if (q == a || *q != '=' || (q[1] != '"' && q[1] != '\''))
                        fail(q, "bad attribute");
                    char quote = q[1];
                    q += 2;
                    while (*q && *q != quote) {
                        if (*q == '<')
                            fail(q, "'<' in an attribute value");
                        q = *q == '&' ? entity(q) : q + 1;
                    }
                    if (!*q)
                        fail(a, "unterminated attribute value");
                    q++;
                }
                count(name);
                if (*q == '/') {
                    p = q + 2;
                } else {
                    if (depth == MAX_DEPTH)
                        fail(p, "too deep");
                    snprintf(stack[depth++], sizeof stack[0], "%s", name);
                    p = q + 1;
                }
            }
        } else if (*p == '&') {
            p = entity(p);
        } else {
            if (depth == 0 && !(*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r'))
                fail(p, "text outside the root element");
            p++;
        }
    }
    if (depth != 0)
        fail(p, "unclosed element at end of file");
    if (roots != 1)
        fail(p, "no root element");
    for (int i = 0; i < n_names; i++)
        printf("%s %ld\n", names[i], counts[i]);
    free(buf);
    return 0;
}
