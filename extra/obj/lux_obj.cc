// lux_obj: OBJ/MTL loading through tinyobjloader, behind the C interface of lux_obj.h.
//
// Loading is two passes over the file held in memory:
//   1. our own check of every line tinyobjloader would act on (`v`, `vn`, `vt`, `f`, recognised
//      exactly as tinyobjloader recognises them), so that every refusal carries its line number and
//      nothing malformed reaches tinyobjloader: it silently reads a bad number as 0, checks only the
//      largest index (not negative ones), and its quad triangulation indexes positions unchecked;
//   2. tinyobjloader's LoadObj (triangulation off: we split faces as fans ourselves), with an MTL
//      reader that resolves `mtllib` beside the OBJ; its result is bounds-checked again anyway.
// Every C++ exception (std::bad_alloc on a huge file) is caught at the C boundary.

#include "obj/lux_obj.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <set>
#include <streambuf>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

struct LoadError {
    size_t line;  // 0: no line
    std::string message;
};

void set_err(char *err, size_t err_size, const std::string &name, const LoadError &e)
{
    if (!err || err_size == 0)
        return;
    if (e.line)
        std::snprintf(err, err_size, "%s:%zu: %s", name.c_str(), e.line, e.message.c_str());
    else
        std::snprintf(err, err_size, "%s: %s", name.c_str(), e.message.c_str());
}

bool is_space(char c) { return c == ' ' || c == '\t'; }
bool is_delim(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A token for messages: at most 32 bytes, non-printable bytes as '?'.
std::string quote(const char *p, size_t n)
{
    std::string s = "'";
    for (size_t i = 0; i < n && i < 32; i++)
        s += (p[i] >= 0x20 && p[i] < 0x7f) ? p[i] : '?';
    if (n > 32)
        s += "...";
    return s + "'";
}

// Strict decimal: [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit.
bool parse_number(const char *p, size_t n, float *out, std::string *why)
{
    size_t i = 0, digits = 0;
    if (i < n && (p[i] == '+' || p[i] == '-'))
        i++;
    while (i < n && p[i] >= '0' && p[i] <= '9')
        i++, digits++;
    if (i < n && p[i] == '.') {
        i++;
        while (i < n && p[i] >= '0' && p[i] <= '9')
            i++, digits++;
    }
    if (digits && i < n && (p[i] == 'e' || p[i] == 'E')) {
        size_t e = 0;
        i++;
        if (i < n && (p[i] == '+' || p[i] == '-'))
            i++;
        while (i < n && p[i] >= '0' && p[i] <= '9')
            i++, e++;
        if (!e)
            digits = 0;
    }
    if (!digits || i != n || n > 64) {
        *why = "bad number " + quote(p, n);
        return false;
    }
    char buf[72];
    std::memcpy(buf, p, n);
    buf[n] = '\0';
    double v = std::strtod(buf, nullptr);
    if (!(std::fabs(v) <= FLT_MAX)) {
        *why = "number out of range " + quote(p, n);
        return false;
    }
    *out = static_cast<float>(v);
    return true;
}

// An OBJ index: a non-zero decimal integer; resolved to 0-based against `defined` (relative) or
// `total` (absolute). Returns false with a reason.
bool parse_index(const char *p, size_t n, long defined, long total, const char *what,
                 const char *plural, std::string *why)
{
    size_t i = 0;
    bool neg = false;
    if (i < n && (p[i] == '+' || p[i] == '-'))
        neg = p[i++] == '-';
    if (i == n) {
        *why = std::string("bad ") + what + " index " + quote(p, n);
        return false;
    }
    long v = 0;
    for (; i < n; i++) {
        if (p[i] < '0' || p[i] > '9') {
            *why = std::string("bad ") + what + " index " + quote(p, n);
            return false;
        }
        if (v <= LUX_OBJ_MAX_COUNT)
            v = v * 10 + (p[i] - '0');
    }
    if (v == 0) {
        *why = std::string(what) + " index 0 (OBJ indices start at 1)";
        return false;
    }
    if (neg ? v > defined : v > total) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s index %s out of range (%ld %s defined%s)", what,
                      quote(p, n).c_str(), neg ? defined : total, plural,
                      neg ? " before this line" : "");
        *why = buf;
        return false;
    }
    return true;
}

struct Line {
    const char *p;  // after leading blanks
    size_t n;
    size_t no;
};

// Lines as tinyobjloader's safeGetline splits them: "\n", "\r\n" or "\r".
template <class F> bool for_each_line(const char *data, size_t size, F f)
{
    size_t i = 0, no = 0;
    while (i < size) {
        size_t s = i;
        while (i < size && data[i] != '\n' && data[i] != '\r')
            i++;
        size_t e = i;
        if (i < size) {
            if (data[i] == '\r' && i + 1 < size && data[i + 1] == '\n')
                i++;
            i++;
        }
        no++;
        while (s < e && is_space(data[s]))
            s++;
        Line line = {data + s, e - s, no};
        if (!f(line))
            return false;
    }
    return true;
}

enum Kind { K_OTHER, K_V, K_VN, K_VT, K_F };

Kind kind_of(const Line &l)
{
    const char *t = l.p;
    size_t n = l.n;
    if (n >= 2 && t[0] == 'v' && is_space(t[1]))
        return K_V;
    if (n >= 3 && t[0] == 'v' && t[1] == 'n' && is_space(t[2]))
        return K_VN;
    if (n >= 3 && t[0] == 'v' && t[1] == 't' && is_space(t[2]))
        return K_VT;
    if (n >= 2 && t[0] == 'f' && is_space(t[1]))
        return K_F;
    return K_OTHER;
}

// Split [p, p+n) into tokens separated by blanks and '\r'.
void tokens(const char *p, size_t n, std::vector<std::pair<const char *, size_t> > *out)
{
    out->clear();
    size_t i = 0;
    while (i < n) {
        while (i < n && is_delim(p[i]))
            i++;
        size_t s = i;
        while (i < n && !is_delim(p[i]))
            i++;
        if (i > s)
            out->push_back(std::make_pair(p + s, i - s));
    }
}

// Pass 1: check every line tinyobjloader acts on. Counts of the file in *nv, *nvn, *ntri.
bool check_text(const char *data, size_t size, long *nv, long *nvn, long *ntri, LoadError *e)
{
    long v = 0, vn = 0, vt = 0;
    bool ok = for_each_line(data, size, [&](const Line &l) {
        switch (kind_of(l)) {
        case K_V: v++; break;
        case K_VN: vn++; break;
        case K_VT: vt++; break;
        default: break;
        }
        return true;
    });
    (void)ok;
    if (v > LUX_OBJ_MAX_COUNT || vn > LUX_OBJ_MAX_COUNT || vt > LUX_OBJ_MAX_COUNT) {
        e->line = 0;
        e->message = "too many vertices (limit " + std::to_string(LUX_OBJ_MAX_COUNT) + ")";
        return false;
    }
    long cv = 0, cvn = 0, cvt = 0, tris = 0;
    std::vector<std::pair<const char *, size_t> > tok;
    std::string why;
    ok = for_each_line(data, size, [&](const Line &l) {
        Kind k = kind_of(l);
        if (k == K_OTHER)
            return true;
        if (k == K_VT) {
            cvt++;
            return true;
        }
        size_t skip = (k == K_VN) ? 3 : 2;
        tokens(l.p + skip, l.n - skip, &tok);
        e->line = l.no;
        if (k == K_V || k == K_VN) {
            size_t lo = 3, hi = (k == K_V) ? 7 : 3;
            if (tok.size() < lo || tok.size() > hi) {
                e->message = (k == K_V) ? "'v' needs 3 numbers (x y z, then w or r g b at most)"
                                        : "'vn' needs 3 numbers";
                return false;
            }
            for (size_t i = 0; i < tok.size(); i++) {
                float f;
                if (!parse_number(tok[i].first, tok[i].second, &f, &why)) {
                    e->message = why;
                    return false;
                }
            }
            (k == K_V ? cv : cvn)++;
            return true;
        }
        // a face
        if (tok.size() < 3 || tok.size() > 255) {
            e->message = tok.size() < 3 ? "face with fewer than 3 vertices"
                                        : "face with more than 255 vertices (tinyobjloader's limit)";
            return false;
        }
        for (size_t i = 0; i < tok.size(); i++) {
            const char *p = tok[i].first;
            size_t n = tok[i].second;
            if (std::count(p, p + n, '/') > 2) {
                e->message = "bad face corner " + quote(p, n);
                return false;
            }
            const char *s1 = static_cast<const char *>(std::memchr(p, '/', n));
            size_t n0 = s1 ? static_cast<size_t>(s1 - p) : n;
            if (!parse_index(p, n0, cv, v, "vertex", "vertices", &why)) {
                e->message = why;
                return false;
            }
            if (!s1)
                continue;
            const char *q = s1 + 1;
            size_t rest = n - n0 - 1;
            const char *s2 = static_cast<const char *>(std::memchr(q, '/', rest));
            size_t n1 = s2 ? static_cast<size_t>(s2 - q) : rest;
            if (n1 == 0 && !s2) {
                e->message = "bad face corner " + quote(p, n);
                return false;
            }
            if (n1 > 0 && !parse_index(q, n1, cvt, vt, "texture coordinate", "texture coordinates", &why)) {
                e->message = why;
                return false;
            }
            if (s2) {
                const char *r = s2 + 1;
                size_t n2 = rest - n1 - 1;
                if (n2 == 0 || std::memchr(r, '/', n2)) {
                    e->message = "bad face corner " + quote(p, n);
                    return false;
                }
                if (!parse_index(r, n2, cvn, vn, "normal", "normals", &why)) {
                    e->message = why;
                    return false;
                }
            }
        }
        tris += static_cast<long>(tok.size()) - 2;
        if (tris > LUX_OBJ_MAX_COUNT) {
            e->message = "too many triangles (limit " + std::to_string(LUX_OBJ_MAX_COUNT) + ")";
            return false;
        }
        return true;
    });
    if (!ok)
        return false;
    if (tris == 0) {
        e->line = 0;
        e->message = "no faces to draw (points and lines are not drawn)";
        return false;
    }
    *nv = v;
    *nvn = vn;
    *ntri = tris;
    return true;
}

bool read_file(const std::string &path, std::string *out, LoadError *e)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        e->line = 0;
        e->message = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    out->clear();
    char buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
        if (out->size() + n > LUX_OBJ_MAX_FILE_SIZE) {
            std::fclose(f);
            e->line = 0;
            e->message = "file larger than 1 GiB";
            return false;
        }
        out->append(buf, n);
    }
    bool bad = std::ferror(f) != 0;
    int code = errno;
    std::fclose(f);
    if (bad) {
        e->line = 0;
        e->message = std::string("read error: ") + std::strerror(code);
        return false;
    }
    return true;
}

// Text check shared by OBJ and MTL: no UTF-16, no NUL; a UTF-8 BOM is skipped (*skip = 3).
bool check_encoding(const std::string &s, size_t *skip, LoadError *e)
{
    *skip = 0;
    const unsigned char *u = reinterpret_cast<const unsigned char *>(s.data());
    if (s.size() >= 2 && ((u[0] == 0xFE && u[1] == 0xFF) || (u[0] == 0xFF && u[1] == 0xFE))) {
        e->line = 1;
        e->message = "UTF-16 text (save the file as UTF-8 or ASCII)";
        return false;
    }
    if (s.size() >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF)
        *skip = 3;
    const void *nul = std::memchr(s.data(), '\0', s.size());
    if (nul) {
        size_t at = static_cast<size_t>(static_cast<const char *>(nul) - s.data()), line = 1;
        for (size_t i = 0; i < at; i++)
            if (s[i] == '\n' || (s[i] == '\r' && (i + 1 >= s.size() || s[i + 1] != '\n')))
                line++;
        e->line = line;
        e->message = (s.size() >= 2 && (u[0] == 0 || u[1] == 0))
                         ? "UTF-16 text (save the file as UTF-8 or ASCII)"
                         : "binary data (NUL byte): not an OBJ text file";
        return false;
    }
    return true;
}

std::string dir_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}

// An MTL file, read only if it is a regular file (a FIFO would block, /dev/zero never ends) of at
// most LUX_OBJ_MAX_MTL_SIZE bytes. 1: read; 0: not readable, which the caller treats like a
// missing file (a warning); -1: too large (an error); 2: its *id is in `done` (not read again).
int read_mtl(const std::string &path, std::string *out, LoadError *e, std::pair<dev_t, ino_t> *id,
             const std::set<std::pair<dev_t, ino_t> > &done)
{
    e->line = 0;
    struct stat st;
    // stat first: opening a device or FIFO just to look at it could block or have side effects
    if (stat(path.c_str(), &st) != 0) {
        e->message = std::string("cannot open: ") + std::strerror(errno);
        return 0;
    }
    if (!S_ISREG(st.st_mode)) {
        e->message = "not a regular file";
        return 0;
    }
    *id = std::make_pair(st.st_dev, st.st_ino);
    if (done.count(*id))
        return 2;
    const char *too_large = "MTL file larger than 64 MiB";
    if (static_cast<unsigned long long>(st.st_size) > LUX_OBJ_MAX_MTL_SIZE) {
        e->message = too_large;
        return -1;
    }
    // O_NONBLOCK and fstat: the name may have been replaced by a FIFO since the stat
    int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        e->message = std::string("cannot open: ") + std::strerror(errno);
        return 0;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        e->message = "not a regular file";
        return 0;
    }
    *id = std::make_pair(st.st_dev, st.st_ino);
    out->clear();
    char buf[65536];
    for (;;) {
        ssize_t n = read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            e->message = std::string("read error: ") + std::strerror(errno);
            close(fd);
            return 0;
        }
        if (n == 0)
            break;
        if (out->size() + static_cast<size_t>(n) > LUX_OBJ_MAX_MTL_SIZE) {  // it grew
            close(fd);
            e->message = too_large;
            return -1;
        }
        out->append(buf, static_cast<size_t>(n));
    }
    close(fd);
    return 1;
}

bool finite3(const tinyobj::real_t v[3])
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// A trimmed MTL line starting with `key` and a blank, as tinyobjloader's LoadMtl matches it.
bool mtl_key(const Line &l, const char *key)
{
    size_t n = l.n, k = std::strlen(key);
    while (n > 0 && is_space(l.p[n - 1]))
        n--;
    return n > k && std::memcmp(l.p, key, k) == 0 && is_space(l.p[k]);
}

// The line that gave material `index` (0-based within this file) its `key` value: LoadMtl makes
// one material per `newmtl` (or one for the whole file if there is none), and the last such
// statement in the material's block wins. 0 if not found.
size_t mtl_line(const std::string &text, size_t index, const char *key)
{
    bool any_newmtl = false;
    for_each_line(text.data(), text.size(), [&](const Line &l) {
        any_newmtl = mtl_key(l, "newmtl");
        return !any_newmtl;
    });
    long block = any_newmtl ? -1 : 0, want = static_cast<long>(index);
    size_t found = 0;
    for_each_line(text.data(), text.size(), [&](const Line &l) {
        if (mtl_key(l, "newmtl"))
            block++;
        else if (block == want && mtl_key(l, key))
            found = l.no;
        return block <= want;
    });
    return found;
}

// One pass over an MTL's statements before LoadMtl reads them: counts its materials (refused past
// LUX_OBJ_MAX_MATERIALS with `first` already loaded: LoadMtl keeps about 2 KB each, a 4 MiB MTL
// took 1 GB) and reads the numbers of the statements whose values lux uses (Ka Kd Ks Ke: 1 or 3,
// Ns d Tr: 1) as strictly as the OBJ's: tinyobjloader reads "nan", "x" or "1,5" as 0 without a
// word. grey[m] gets, for material m of the file, bit c set when colour c (Ka, Kd, Ks, Ke) is
// given by one number in its last statement (the MTL rule: g and b equal r; tinyobjloader makes
// them 0). Materials as LoadMtl makes them: one per `newmtl`, statements before the first one
// belong to none, and a file without `newmtl` is one material. The message names the material.
bool scan_mtl(const std::string &text, size_t first, std::vector<uint8_t> *grey, LoadError *e)
{
    static const char *const keys[] = {"Ka", "Kd", "Ks", "Ke", "Ns", "d", "Tr"};
    std::string name;
    size_t count = first;
    uint8_t before = 0; // the flags of statements before any `newmtl`
    std::vector<std::pair<const char *, size_t> > tok;
    // one more material at line `no` (0: the file as a whole); false past the limit
    auto another = [&](size_t no) {
        if (++count <= LUX_OBJ_MAX_MATERIALS)
            return true;
        e->line = no;
        e->message = "more than " + std::to_string(LUX_OBJ_MAX_MATERIALS) + " materials";
        return false;
    };
    grey->clear();
    bool ok = for_each_line(text.data(), text.size(), [&](const Line &l) {
        size_t n = l.n;
        while (n > 0 && is_space(l.p[n - 1]))
            n--;
        if (mtl_key(l, "newmtl")) {
            if (!another(l.no))
                return false;
            size_t a = 6;
            while (a < n && is_space(l.p[a]))
                a++;
            name.assign(l.p + a, n - a);
            grey->push_back(0);
            return true;
        }
        for (int k = 0; k < static_cast<int>(sizeof keys / sizeof keys[0]); k++) {
            const char *key = keys[k];
            // (a bare key too, which tinyobjloader skips: it gives no number at all)
            if (!mtl_key(l, key) && !(n == std::strlen(key) && std::memcmp(l.p, key, n) == 0))
                continue;
            const bool colour = k < 4;
            const std::string what = "material " + quote(name.data(), name.size()) + ": " + key;
            tokens(l.p, n, &tok); // the key, then its numbers
            const int numbers = static_cast<int>(tok.size()) - 1;
            for (size_t t = 1; t < tok.size(); t++) {
                float v;
                std::string why;
                if (!parse_number(tok[t].first, tok[t].second, &v, &why)) {
                    e->line = l.no;
                    e->message = why.compare(0, 6, "number") == 0 ? what + " is not a finite number"
                                                                  : what + ": " + why;
                    return false;
                }
            }
            if (colour ? numbers != 1 && numbers != 3 : numbers != 1) {
                e->line = l.no;
                e->message = what + (colour ? " takes 1 or 3 numbers" : " takes 1 number");
                return false;
            }
            if (colour) { // the last statement of a colour wins
                uint8_t &flags = grey->empty() ? before : grey->back();
                flags = static_cast<uint8_t>(numbers == 1 ? flags | (1u << k) : flags & ~(1u << k));
            }
            return true;
        }
        return true;
    });
    if (ok && grey->empty()) {
        grey->push_back(before); // no `newmtl`: the whole file is one material
        ok = another(0);
    }
    return ok;
}

// A material must have finite colours and Ns (tinyobjloader turns 1e39 into inf and 0e999 into
// nan). The message names the statement; e->line is its line in the MTL, or 0.
bool check_material(const tinyobj::material_t &m, const std::string &text, size_t index,
                    LoadError *e)
{
    const char *key = nullptr;
    if (!finite3(m.ambient))
        key = "Ka";
    else if (!finite3(m.diffuse))
        key = "Kd";
    else if (!finite3(m.specular))
        key = "Ks";
    else if (!finite3(m.emission))
        key = "Ke";
    else if (!std::isfinite(m.shininess))
        key = "Ns";
    else if (!std::isfinite(m.dissolve))  // from the last `d`; without one, the last `Tr`
        key = mtl_line(text, index, "d") ? "d" : "Tr";
    if (!key)
        return true;
    e->line = mtl_line(text, index, key);
    e->message = "material " + quote(m.name.data(), m.name.size()) + ": " + key +
                 " is not a finite number";
    return false;
}

// The warnings of a load, bounded: tinyobjloader appends a line for every unknown `usemtl`, so a
// large OBJ could build a string several times its own size (1,000,000 such lines: 40 MB, kept
// with the mesh). Kept: the first kMaxLines distinct lines (kMaxBytes at most); repeats are
// dropped, the rest only counted.
class Warnings {
  public:
    Warnings() : more_(0) {}
    bool full() const { return seen_.size() >= kMaxLines; }
    void drop() { more_++; }
    // Take the lines added to w since the last call (all of it if `all`, else its whole lines).
    void take(std::string *w, bool all)
    {
        size_t end = all ? w->size() : w->rfind('\n') + 1;  // npos + 1 == 0: nothing yet
        for (size_t i = 0; i < end;) {
            size_t e = w->find('\n', i);
            e = (e == std::string::npos || e >= end) ? end : e + 1;
            std::string line = w->substr(i, e - i);
            if (line.back() != '\n')
                line += '\n';
            i = e;
            if (seen_.count(line))
                continue;  // a repeat says nothing new
            if (full() || kept_.size() + line.size() > kMaxBytes) {
                more_++;
                continue;
            }
            seen_.insert(line);
            kept_ += line;
        }
        w->erase(0, end);
    }
    std::string text() const
    {
        if (!more_)
            return kept_;
        return kept_ + std::to_string(more_) +
               " more warning lines not listed (beyond the first " + std::to_string(kMaxLines) +
               " different ones)\n";
    }

  private:
    static const size_t kMaxLines = 100, kMaxBytes = 16384;
    std::string kept_;
    std::set<std::string> seen_;
    size_t more_;
};

// LoadObj's input: the text in place, 64 KiB at a time; before each piece the warnings of the
// previous one are taken into `warnings` (LoadObj only appends to its warning string).
class ChunkBuf : public std::streambuf {
  public:
    ChunkBuf(const char *p, size_t n, std::string *warn, Warnings *w)
        : p_(p), n_(n), at_(0), warn_(warn), w_(w) {}

  protected:
    int_type underflow() override
    {
        if (gptr() < egptr())
            return traits_type::to_int_type(*gptr());
        if (at_ == n_)
            return traits_type::eof();
        w_->take(warn_, false);
        size_t k = std::min<size_t>(65536, n_ - at_);
        char *b = const_cast<char *>(p_ + at_);  // never written: no putback area is set
        setg(b, b, b + k);
        at_ += k;
        return traits_type::to_int_type(*b);
    }

  private:
    const char *p_;
    size_t n_, at_;
    std::string *warn_;
    Warnings *w_;
};

// `mtllib` files relative to the OBJ's folder (tinyobjloader's own reader splits its search path
// at ':' and would misread such folder names). A missing or unreadable MTL is a warning (once a
// name: it is not looked up again); one that
// is too large or holds a bad value is an error, kept here (LoadObj has no way to stop) and
// reported after LoadObj under the MTL's name. A file already read under another name (a.mtl,
// ./a.mtl) is not read again: that only added copies no `usemtl` could reach, and cost a read of
// up to LUX_OBJ_MAX_MTL_SIZE each time.
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(const std::string &dir, Warnings *w) : dir_(dir), w_(w), failed_(false) {}
    bool operator()(const std::string &id, std::vector<tinyobj::material_t> *materials,
                    std::map<std::string, int> *map, std::string *warn,
                    std::string *err) override
    {
        if (failed_)
            return false;  // no more reading: the load fails anyway
        std::string path = (!id.empty() && id[0] == '/') ? id : dir_ + "/" + id;
        if (unreadable_.count(path))
            return false;  // warned already: not looked up again (an OBJ may name it on every line)
        std::string text;
        LoadError e;
        size_t skip = 0;
        std::pair<dev_t, ino_t> id_read(0, 0);
        int r = read_mtl(path, &text, &e, &id_read, read_);
        if (r == 2)
            return true;  // read already
        if (r < 0)
            return fail(path, e);
        if (r == 0 || !check_encoding(text, &skip, &e)) {
            if (unreadable_bytes_ + path.size() <= kUnreadableBytes && unreadable_.insert(path).second)
                unreadable_bytes_ += path.size();
            // one line per name: a single `mtllib` line may list very many
            if (w_->full())
                w_->drop();
            else if (warn)
                *warn += path + ": " + e.message + " (materials not loaded)\n";
            return false;
        }
        text.erase(0, skip);
        size_t first = materials->size();
        std::vector<uint8_t> grey;
        if (!scan_mtl(text, first, &grey, &e))
            return fail(path, e);
        {
            std::istringstream in(text);
            tinyobj::LoadMtl(map, materials, &in, warn, err);
        }
        for (size_t k = first; k < materials->size(); k++) {
            tinyobj::material_t &mt = (*materials)[k];
            if (!check_material(mt, text, k - first, &e))
                return fail(path, e);
            // a colour given by one number is grey: `Kd 0.5` is 0.5 0.5 0.5
            tinyobj::real_t *colours[4] = {mt.ambient, mt.diffuse, mt.specular, mt.emission};
            uint8_t flags = k - first < grey.size() ? grey[k - first] : 0;
            for (int c = 0; c < 4; c++)
                if (flags & (1u << c))
                    colours[c][1] = colours[c][2] = colours[c][0];
        }
        read_.insert(id_read);
        return true;
    }
    bool failed() const { return failed_; }
    const std::string &error_path() const { return error_path_; }
    // bytes of names remembered as unreadable, at most (beyond, a name is looked up each time)
    static const size_t kUnreadableBytes = 1u << 20;
    const LoadError &error() const { return error_; }

  private:
    bool fail(const std::string &path, const LoadError &e)
    {
        failed_ = true;
        error_path_ = path;
        error_ = e;
        return false;
    }
    std::string dir_;
    Warnings *w_;
    std::set<std::pair<dev_t, ino_t> > read_;
    std::set<std::string> unreadable_;  // missing or not regular files (warned once each)
    size_t unreadable_bytes_ = 0;
    bool failed_;
    std::string error_path_;
    LoadError error_;
};

// "line 12" in a tinyobjloader message, or 0.
size_t line_in(const std::string &msg)
{
    size_t at = msg.find("line ");
    return at == std::string::npos ? 0 : std::strtoul(msg.c_str() + at + 5, nullptr, 10);
}

std::string first_line(const std::string &s)
{
    size_t e = s.find('\n');
    return e == std::string::npos ? s : s.substr(0, e);
}

template <class T> T *c_alloc(size_t n)
{
    void *p = std::calloc(n ? n : 1, sizeof(T));
    if (!p)
        throw std::bad_alloc();
    return static_cast<T *>(p);
}

// The mesh's runs (lux_obj_run): a new run where the material or the kind of normals changes.
std::vector<lux_obj_run> runs_of(const lux_obj_mesh *m)
{
    std::vector<lux_obj_run> runs;
    for (int t = 0; t < m->triangle_count; t++) {
        if (t == 0 || m->triangle_material[t] != m->triangle_material[t - 1] ||
            m->triangle_normals[t] != m->triangle_normals[t - 1]) {
            lux_obj_run r;
            r.first = t;
            r.count = 0;
            r.material = m->triangle_material[t];
            r.normals = m->triangle_normals[t];
            r.min_index = UINT32_MAX;
            r.max_index = 0;
            runs.push_back(r);
        }
        lux_obj_run &r = runs.back();
        r.count++;
        for (int k = 0; k < 3; k++) {
            uint32_t i = m->indices[3 * static_cast<size_t>(t) + static_cast<size_t>(k)];
            r.min_index = i < r.min_index ? i : r.min_index;
            r.max_index = i > r.max_index ? i : r.max_index;
        }
    }
    return runs;
}

// ... kept in the mesh: built aside and then swapped in, so that a mesh keeps its old runs when
// memory runs out (bad_alloc, which the callers turn into an error)
void build_runs(lux_obj_mesh *m)
{
    std::vector<lux_obj_run> runs = runs_of(m);
    lux_obj_run *kept = c_alloc<lux_obj_run>(runs.size());
    std::copy(runs.begin(), runs.end(), kept);
    std::free(m->runs);
    m->runs = kept;
    m->run_count = static_cast<int>(runs.size());
}

void copy4(float dst[4], const tinyobj::real_t src[3], float alpha)
{
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
    dst[3] = alpha;
}

int load(const char *data, size_t size, const std::string &name, const char *mtl_dir,
         lux_obj_mesh **out, char *err, size_t err_size)
{
    LoadError e;
    e.line = 0;
    std::string text(data, size);
    size_t skip = 0;
    long nv = 0, nvn = 0, ntri = 0;
    if (!check_encoding(text, &skip, &e) ||
        !check_text(text.data() + skip, text.size() - skip, &nv, &nvn, &ntri, &e)) {
        set_err(err, err_size, name, e);
        return -1;
    }
    e.line = 0;  // later messages have no OBJ line (not the last one check_text looked at)

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, terr;
    Warnings warnings;
    ChunkBuf buf(text.data() + skip, text.size() - skip, &warn, &warnings);
    std::istream in(&buf);
    MtlReader mtl(mtl_dir ? mtl_dir : "", &warnings);
    // no reader: LoadObj skips `mtllib` without opening anything
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &terr, &in,
                               mtl_dir ? &mtl : nullptr, false, false);
    std::string().swap(text);
    warnings.take(&warn, true);
    warn = warnings.text();
    if (mtl.failed()) {
        set_err(err, err_size, mtl.error_path(), mtl.error());
        return -1;
    }
    if (!ok) {
        e.line = line_in(terr);
        e.message = "tinyobjloader: " + first_line(terr);
        set_err(err, err_size, name, e);
        return -1;
    }
    const long apos = static_cast<long>(attrib.vertices.size() / 3);
    const long anrm = static_cast<long>(attrib.normals.size() / 3);
    if (apos != nv || anrm != nvn) {
        e.message = "internal: tinyobjloader read a different vertex count";
        set_err(err, err_size, name, e);
        return -1;
    }
    for (size_t i = 0; i < attrib.vertices.size(); i++)
        if (!std::isfinite(attrib.vertices[i]) ||
            (i < attrib.normals.size() && !std::isfinite(attrib.normals[i]))) {
            e.message = "a coordinate is not a finite number";
            set_err(err, err_size, name, e);
            return -1;
        }

    lux_obj_mesh *m = c_alloc<lux_obj_mesh>(1);
    struct Guard {
        lux_obj_mesh *m;
        ~Guard() { lux_obj_free(m); }
    } guard = {m};

    // materials
    m->material_count = static_cast<int>(materials.size());
    m->materials = c_alloc<lux_obj_material>(materials.size());
    for (size_t i = 0; i < materials.size(); i++) {
        const tinyobj::material_t &s = materials[i];
        lux_obj_material *d = &m->materials[i];
        std::snprintf(d->name, sizeof d->name, "%s", s.name.c_str());
        copy4(d->ambient, s.ambient, 1.0f);
        copy4(d->diffuse, s.diffuse, s.dissolve);
        copy4(d->specular, s.specular, 1.0f);
        copy4(d->emission, s.emission, 1.0f);
        float ns = s.shininess;  // finite, like the colours: MtlReader checked them
        d->shininess = ns < 0 ? 0 : ns > 128 ? 128 : ns;
    }

    // faces: one vertex per distinct (position, normal) pair; fans
    m->indices = c_alloc<uint32_t>(3 * static_cast<size_t>(ntri));
    m->triangle_material = c_alloc<int>(static_cast<size_t>(ntri));
    m->triangle_normals = c_alloc<unsigned char>(static_cast<size_t>(ntri));
    std::unordered_map<uint64_t, uint32_t> ids;
    std::vector<int> vpos, vnrm;
    bool any_normals = false;
    long t = 0;
    for (size_t s = 0; s < shapes.size(); s++) {
        const tinyobj::mesh_t &mesh = shapes[s].mesh;
        size_t base = 0;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); f++) {
            size_t n = mesh.num_face_vertices[f];
            if (base + n > mesh.indices.size() || n < 3) {
                e.message = "internal: tinyobjloader face list is inconsistent";
                set_err(err, err_size, name, e);
                return -1;
            }
            uint32_t corner[255];
            bool normal[255];
            for (size_t k = 0; k < n; k++) {
                const tinyobj::index_t &ix = mesh.indices[base + k];
                if (ix.vertex_index < 0 || ix.vertex_index >= apos || ix.normal_index < -1 ||
                    ix.normal_index >= anrm) {
                    e.message = "internal: tinyobjloader index out of range";
                    set_err(err, err_size, name, e);
                    return -1;
                }
                uint64_t key = (static_cast<uint64_t>(ix.vertex_index) << 32) |
                               static_cast<uint32_t>(ix.normal_index + 1);
                auto it = ids.find(key);
                if (it == ids.end()) {
                    // a vertex per distinct (position, normal) pair: up to 3 a triangle, so the
                    // positions' and normals' limits do not bound their number
                    if (vpos.size() >= static_cast<size_t>(LUX_OBJ_MAX_COUNT)) {
                        e.line = 0;
                        e.message = "more than " + std::to_string(LUX_OBJ_MAX_COUNT) +
                                    " vertices (distinct position and normal pairs)";
                        set_err(err, err_size, name, e);
                        return -1;
                    }
                    it = ids.emplace(key, static_cast<uint32_t>(vpos.size())).first;
                    vpos.push_back(ix.vertex_index);
                    vnrm.push_back(ix.normal_index);
                }
                corner[k] = it->second;
                normal[k] = ix.normal_index >= 0;
            }
            int mat = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
            if (mat < 0 || mat >= m->material_count)
                mat = -1;
            for (size_t k = 1; k + 1 < n; k++) {
                if (t >= ntri) {
                    e.message = "internal: tinyobjloader read more faces";
                    set_err(err, err_size, name, e);
                    return -1;
                }
                m->indices[3 * t] = corner[0];
                m->indices[3 * t + 1] = corner[k];
                m->indices[3 * t + 2] = corner[k + 1];
                m->triangle_material[t] = mat;
                m->triangle_normals[t] = normal[0] && normal[k] && normal[k + 1];
                any_normals |= m->triangle_normals[t] != 0;
                t++;
            }
            base += n;
        }
    }
    if (t != ntri) {
        e.message = "internal: tinyobjloader read fewer faces";
        set_err(err, err_size, name, e);
        return -1;
    }
    m->triangle_count = static_cast<int>(ntri);
    m->vertex_count = static_cast<int>(vpos.size());
    m->positions = c_alloc<float>(3 * vpos.size());
    m->vertex_position = c_alloc<int>(vpos.size());
    if (any_normals)
        m->normals = c_alloc<float>(3 * vpos.size());
    for (int k = 0; k < 3; k++) {
        m->bounds_min[k] = FLT_MAX;
        m->bounds_max[k] = -FLT_MAX;
    }
    for (size_t i = 0; i < vpos.size(); i++) {
        m->vertex_position[i] = vpos[i];
        for (int k = 0; k < 3; k++) {
            float x = attrib.vertices[3 * static_cast<size_t>(vpos[i]) + static_cast<size_t>(k)];
            m->positions[3 * i + static_cast<size_t>(k)] = x;
            if (x < m->bounds_min[k])
                m->bounds_min[k] = x;
            if (x > m->bounds_max[k])
                m->bounds_max[k] = x;
            if (any_normals)
                m->normals[3 * i + static_cast<size_t>(k)] =
                    vnrm[i] >= 0
                        ? attrib.normals[3 * static_cast<size_t>(vnrm[i]) + static_cast<size_t>(k)]
                        : 0.0f;
        }
    }
    m->position_count = static_cast<int>(nv);
    m->normal_count = static_cast<int>(nvn);
    m->warnings = c_alloc<char>(warn.size() + 1);
    std::memcpy(m->warnings, warn.c_str(), warn.size() + 1);
    build_runs(m);
    guard.m = nullptr;
    *out = m;
    return 0;
}

struct NormalKey {
    int pos;
    uint32_t x, y, z;
    bool operator==(const NormalKey &o) const
    {
        return pos == o.pos && x == o.x && y == o.y && z == o.z;
    }
};
struct NormalKeyHash {
    size_t operator()(const NormalKey &k) const
    {
        uint64_t h = 1469598103934665603ull;
        uint32_t w[4] = {static_cast<uint32_t>(k.pos), k.x, k.y, k.z};
        for (int i = 0; i < 4; i++)
            h = (h ^ w[i]) * 1099511628211ull;
        return static_cast<size_t>(h);
    }
};

uint32_t bits(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

// The crease test of one pair, written exactly as the original per-pair loop had it, so that the
// faster search below keeps every decision (and so every normal) the same.
inline bool within_crease(const double *ft, double lt, const double *fu, double lu, double cosc)
{
    double d = ft[0] * fu[0] + ft[1] * fu[1] + ft[2] * fu[2];
    return !(d < cosc * lt * lu);
}

// One distinct face normal at a position: corners whose triangles have bit-identical normals
// (degenerate fans repeat one face thousands of times) are tested once and counted `w` times.
struct NormalGroup {
    const double *n;
    double len;  // |n| as the pair test computes it
    double w;
    double u[3]; // n / len, for the cone tree
};

double angle_between(const double *a, const double *b)
{
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
                      a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// Sums, for one query normal, the weighted normals within the crease among many distinct ones at a
// position. Each node bounds its unit normals by a cone (axis c, half-angle r plus a margin, kept as
// cos and sin) and holds their weighted sum: a node surely inside the crease is added whole, one
// surely outside is skipped, and only normals near the crease boundary get the exact pair test.
// "Surely" leaves a margin of 1e-12 in cosine, far above the rounding of the exact test (~1e-15),
// so the result is that of testing every pair, up to summation order. Building is O(D log D); a
// query is O(log D) plus the normals near its boundary: few for the fan around a surface vertex,
// whose normals trace a curve. Junk (very many unrelated faces at one point: O(D^1.5)) or contrived
// files (many normals at almost exactly the crease angle apart: O(D^2)) could take long, so the
// work is bounded by `budget`; once it is spent, undecided nodes below kCoarseDepth count as inside
// when their axis is (approximate normals, in bounded time).
class ConeTree {
  public:
    ConeTree(const std::vector<NormalGroup> &g, const std::vector<uint32_t> &items, double cosc)
        : g_(g), item_(items), where_(g.size()), cosc_(cosc)
    {
        nodes_.reserve(2 * items.size() / kLeaf + 2);
        build(0, static_cast<uint32_t>(item_.size()));
        for (uint32_t i = 0; i < item_.size(); i++)
            where_[item_[i]] = i;
    }

    // Every pair at the position within the crease? (All normals within half the crease of one axis.)
    bool all_within() const
    {
        const Node &r = nodes_[0];
        return r.cr > 0 && r.cr * r.cr - r.sr * r.sr >= cosc_ + kMargin;
    }

    // s += the sum for group q: others within the crease with their weight; q itself with its
    // weight if it passes its own test (it always does unless crease ~ 0), else once (the corner's
    // own triangle always counts).
    void query(uint32_t q, double s[3], long long *budget) const
    {
        const NormalGroup &gq = g_[q];
        uint32_t stack[64][2];  // node, depth (the depth is at most log2(2^26 / kLeaf) + 1)
        int top = 0;
        stack[top][0] = 0, stack[top++][1] = 0;
        while (top > 0) {
            --top;
            const Node &nd = nodes_[stack[top][0]];
            const uint32_t depth = stack[top][1];
            double ca = gq.u[0] * nd.c[0] + gq.u[1] * nd.c[1] + gq.u[2] * nd.c[2];
            double x[3] = {gq.u[1] * nd.c[2] - gq.u[2] * nd.c[1],
                           gq.u[2] * nd.c[0] - gq.u[0] * nd.c[2],
                           gq.u[0] * nd.c[1] - gq.u[1] * nd.c[0]};
            double sa = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            // inside: cos(a + r) >= cosc with a + r <= pi (r < pi/2 keeps that test simple)
            if (nd.cr > 0 && sa * nd.cr + ca * nd.sr >= 0 &&
                ca * nd.cr - sa * nd.sr >= cosc_ + kMargin) {
                add(s, nd.sum, 1.0);
                continue;
            }
            // outside: a > r and cos(a - r) < cosc
            if (sa * nd.cr - ca * nd.sr > 0 && ca * nd.cr + sa * nd.sr < cosc_ - kMargin)
                continue;
            if (*budget <= 0 && depth >= kCoarseDepth) {
                if (ca >= cosc_)
                    add(s, nd.sum, 1.0);
                else if (where_[q] >= nd.lo && where_[q] < nd.hi)
                    add(s, gq.n, 1.0);  // the corner's own triangle
                continue;
            }
            --*budget;
            if (nd.kid[0] == 0) {
                *budget -= nd.hi - nd.lo;
                for (uint32_t i = nd.lo; i < nd.hi; i++) {
                    const NormalGroup &h = g_[item_[i]];
                    if (within_crease(gq.n, gq.len, h.n, h.len, cosc_))
                        add(s, h.n, h.w);
                    else if (item_[i] == q)
                        add(s, h.n, 1.0);
                }
                continue;
            }
            stack[top][0] = nd.kid[1], stack[top++][1] = depth + 1;
            stack[top][0] = nd.kid[0], stack[top++][1] = depth + 1;
        }
    }

  private:
    static const uint32_t kLeaf = 8;
    static const uint32_t kCoarseDepth = 6;  // out of budget: at most 2^7 nodes per query
    static constexpr double kMargin = 1e-12;
    struct Node {
        double c[3], cr, sr, sum[3];
        uint32_t lo, hi, kid[2];  // kid[0] == 0: a leaf
    };

    static void add(double s[3], const double *v, double w)
    {
        s[0] += w * v[0], s[1] += w * v[1], s[2] += w * v[2];
    }

    uint32_t build(uint32_t lo, uint32_t hi)
    {
        Node nd;
        nd.lo = lo, nd.hi = hi, nd.kid[0] = nd.kid[1] = 0;
        double m[3] = {0, 0, 0}, bmin[3] = {2, 2, 2}, bmax[3] = {-2, -2, -2};
        nd.sum[0] = nd.sum[1] = nd.sum[2] = 0;
        for (uint32_t i = lo; i < hi; i++) {
            const NormalGroup &h = g_[item_[i]];
            add(nd.sum, h.n, h.w);
            for (int k = 0; k < 3; k++) {
                m[k] += h.u[k];
                bmin[k] = std::min(bmin[k], h.u[k]);
                bmax[k] = std::max(bmax[k], h.u[k]);
            }
        }
        double ml = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        const double *axis = g_[item_[lo]].u;  // any axis is valid; the mean is the tightest guess
        if (ml > 1e-9 * (hi - lo))
            for (int k = 0; k < 3; k++)
                nd.c[k] = m[k] / ml;
        else
            for (int k = 0; k < 3; k++)
                nd.c[k] = axis[k];
        double r = 0;
        for (uint32_t i = lo; i < hi; i++)
            r = std::max(r, angle_between(nd.c, g_[item_[i]].u));
        r = std::min(r + 1e-9, 3.14159265358979323846);
        nd.cr = std::cos(r), nd.sr = std::sin(r);
        uint32_t self = static_cast<uint32_t>(nodes_.size());
        nodes_.push_back(nd);
        if (hi - lo > kLeaf) {
            int ax = 0;
            for (int k = 1; k < 3; k++)
                if (bmax[k] - bmin[k] > bmax[ax] - bmin[ax])
                    ax = k;
            uint32_t mid = lo + (hi - lo) / 2;
            std::nth_element(item_.begin() + lo, item_.begin() + mid, item_.begin() + hi,
                             [&](uint32_t a, uint32_t b) { return g_[a].u[ax] < g_[b].u[ax]; });
            uint32_t a = build(lo, mid);
            uint32_t b = build(mid, hi);
            nodes_[self].kid[0] = a, nodes_[self].kid[1] = b;
        }
        return self;
    }

    const std::vector<NormalGroup> &g_;
    std::vector<uint32_t> item_;   // group ids, in tree order
    std::vector<uint32_t> where_;  // group id -> place in item_
    std::vector<Node> nodes_;
    double cosc_;
};

// Smooth normals. For each corner: the sum of the face normals at its OBJ position that pass the
// crease test against its own face (see within_crease), normalised. Comparing every pair of the C
// corners at a position is O(C^2) (34 s for a degenerate fan), so, per position:
//   1. corners are grouped by bit-identical face normal, in order of first appearance: O(C log C);
//   2. crease >= 180, or a zero face normal (which passes every test): the plain sum of all, in
//      corner order (what the pairwise loop added);
//   3. up to kDirect distinct normals: every pair of groups, O(kDirect) per corner; with no
//      repeated normal this adds the same terms in the same order as the pairwise loop;
//   4. more: a ConeTree (all pairs within the crease: the plain sum, as in 2), which may add in
//      another order (results differ in the last bits at most).
// So the whole is O(n log n) in the n corners, plus ConeTree queries within a work budget.
int smooth(lux_obj_mesh *m, float crease, char *err, size_t err_size)
{
    const size_t T = static_cast<size_t>(m->triangle_count);
    const size_t P = static_cast<size_t>(m->position_count);
    const size_t kDirect = 64;
    std::vector<double> fn(3 * T);
    for (size_t t = 0; t < T; t++) {
        const float *a = m->positions + 3 * m->indices[3 * t];
        const float *b = m->positions + 3 * m->indices[3 * t + 1];
        const float *c = m->positions + 3 * m->indices[3 * t + 2];
        double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        fn[3 * t] = u[1] * v[2] - u[2] * v[1];
        fn[3 * t + 1] = u[2] * v[0] - u[0] * v[2];
        fn[3 * t + 2] = u[0] * v[1] - u[1] * v[0];
    }
    // corners around each OBJ position (compressed rows), in corner order
    std::vector<uint32_t> start(P + 1, 0), around(3 * T);
    for (size_t i = 0; i < 3 * T; i++)
        start[static_cast<size_t>(m->vertex_position[m->indices[i]]) + 1]++;
    for (size_t p = 0; p < P; p++)
        start[p + 1] += start[p];
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t i = 0; i < 3 * T; i++)
            around[fill[static_cast<size_t>(m->vertex_position[m->indices[i]])]++] =
                static_cast<uint32_t>(i);
    }

    const bool all = crease >= 180.0f;
    const double cosc = std::cos(double(crease < 0 ? 0 : crease) * 3.14159265358979323846 / 180.0);
    long long budget = (1LL << 26) + 16LL * static_cast<long long>(3 * T);
    std::vector<float> cn(9 * T, 0.0f);  // the new normal of each corner to smooth
    struct Key {
        uint64_t b[3];
        uint32_t slot;
        bool operator<(const Key &o) const
        {
            if (b[0] != o.b[0])
                return b[0] < o.b[0];
            if (b[1] != o.b[1])
                return b[1] < o.b[1];
            if (b[2] != o.b[2])
                return b[2] < o.b[2];
            return slot < o.slot;
        }
    };
    std::vector<Key> keys;
    std::vector<std::pair<uint32_t, uint32_t> > runs;  // (first slot, first key) of each group
    std::vector<uint32_t> slot_group, nonzero;
    std::vector<NormalGroup> groups;
    std::vector<double> gsum;
    std::vector<unsigned char> wanted;
    for (size_t p = 0; p < P; p++) {
        const uint32_t b = start[p], e = start[p + 1];
        bool any = false;
        for (uint32_t k = b; k < e && !any; k++)
            any = !m->triangle_normals[around[k] / 3];
        if (!any)
            continue;
        double total[3] = {0, 0, 0};
        for (uint32_t k = b; k < e; k++) {
            const double *f = &fn[3 * (around[k] / 3)];
            total[0] += f[0], total[1] += f[1], total[2] += f[2];
        }
        // 1. groups of identical normals, numbered in order of first appearance
        keys.clear();
        for (uint32_t k = b; k < e; k++) {
            Key key;
            std::memcpy(key.b, &fn[3 * (around[k] / 3)], sizeof key.b);
            key.slot = k - b;
            keys.push_back(key);
        }
        std::sort(keys.begin(), keys.end());
        runs.clear();
        for (size_t i = 0; i < keys.size(); i++)
            if (i == 0 || std::memcmp(keys[i].b, keys[i - 1].b, sizeof keys[i].b) != 0)
                runs.push_back(std::make_pair(keys[i].slot, static_cast<uint32_t>(i)));
        std::sort(runs.begin(), runs.end());
        slot_group.assign(e - b, 0);
        groups.assign(runs.size(), NormalGroup());
        wanted.assign(runs.size(), 0);
        nonzero.clear();
        for (size_t g = 0; g < runs.size(); g++) {
            NormalGroup &ng = groups[g];
            size_t i = runs[g].second;
            ng.n = &fn[3 * (around[b + keys[i].slot] / 3)];
            ng.len = std::sqrt(ng.n[0] * ng.n[0] + ng.n[1] * ng.n[1] + ng.n[2] * ng.n[2]);
            ng.w = 0;
            for (; i < keys.size() && std::memcmp(keys[i].b, ng.n, sizeof keys[i].b) == 0; i++) {
                slot_group[keys[i].slot] = static_cast<uint32_t>(g);
                ng.w += 1;
                wanted[g] |= !m->triangle_normals[around[b + keys[i].slot] / 3];
            }
            if (ng.len > 0) {
                for (int k = 0; k < 3; k++)
                    ng.u[k] = ng.n[k] / ng.len;
                nonzero.push_back(static_cast<uint32_t>(g));
            }
        }
        // 2-4. the sum for each group that has corners to smooth
        gsum.assign(3 * groups.size(), 0.0);
        bool plain = all;
        std::unique_ptr<ConeTree> tree;
        if (!plain && nonzero.size() > kDirect) {
            tree.reset(new ConeTree(groups, nonzero, cosc));
            plain = tree->all_within();
        }
        for (size_t g = 0; g < groups.size(); g++) {
            if (!wanted[g])
                continue;
            double *s = &gsum[3 * g];
            const NormalGroup &ng = groups[g];
            if (plain || !(ng.len > 0)) {
                s[0] = total[0], s[1] = total[1], s[2] = total[2];
            } else if (tree) {
                tree->query(static_cast<uint32_t>(g), s, &budget);
            } else {
                for (size_t j = 0; j < nonzero.size(); j++) {
                    const NormalGroup &h = groups[nonzero[j]];
                    // the corner's own triangle counts even if its group fails its own test
                    double w = within_crease(ng.n, ng.len, h.n, h.len, cosc) ? h.w
                               : nonzero[j] == g ? 1.0 : 0.0;
                    if (w > 0)  // w * x is x exactly for w = 1
                        s[0] += w * h.n[0], s[1] += w * h.n[1], s[2] += w * h.n[2];
                }
            }
        }
        for (uint32_t k = b; k < e; k++) {
            uint32_t i = around[k];
            if (m->triangle_normals[i / 3])
                continue;
            const double *ft = &fn[3 * (i / 3)];
            double s[3];
            std::memcpy(s, &gsum[3 * slot_group[k - b]], sizeof s);
            double l = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
            if (!(l > 0) || !std::isfinite(l)) {
                double lt = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
                s[0] = ft[0], s[1] = ft[1], s[2] = ft[2], l = lt;
                if (!(l > 0) || !std::isfinite(l))
                    s[0] = 0, s[1] = 0, s[2] = 1, l = 1;
            }
            for (int c = 0; c < 3; c++)
                cn[3 * i + static_cast<size_t>(c)] = float(s[c] / l);
        }
    }

    std::vector<double>().swap(fn);  // room for the vertex arrays below
    std::vector<uint32_t>().swap(around);

    // one vertex per distinct (position, normal) the triangles use, numbered in triangle order:
    // triangles with normals keep their vertices, the others get new ones; vertices only they used
    // are dropped (kept, they broke that rule and could take the mesh past LUX_OBJ_MAX_COUNT)
    std::vector<float> pos, nrm;
    std::vector<int> vp;
    std::vector<uint32_t> kept(static_cast<size_t>(m->vertex_count), UINT32_MAX);
    std::unordered_map<NormalKey, uint32_t, NormalKeyHash> ids;
    std::vector<uint32_t> idx(3 * T);
    for (size_t t = 0; t < T; t++) {
        for (int c = 0; c < 3; c++) {
            uint32_t vtx = m->indices[3 * t + static_cast<size_t>(c)];
            int p = m->vertex_position[vtx];
            const float *n = m->triangle_normals[t] ? m->normals + 3 * static_cast<size_t>(vtx)
                                                    : &cn[9 * t + 3 * static_cast<size_t>(c)];
            uint32_t *id = &kept[vtx];
            if (!m->triangle_normals[t]) {
                NormalKey key = {p, bits(n[0]), bits(n[1]), bits(n[2])};
                id = &ids.emplace(key, UINT32_MAX).first->second;
            }
            if (*id == UINT32_MAX) {
                if (vp.size() >= static_cast<size_t>(LUX_OBJ_MAX_COUNT)) {
                    if (err && err_size)
                        std::snprintf(err, err_size, "smooth normals: more than %d vertices",
                                      LUX_OBJ_MAX_COUNT);
                    return -1;
                }
                *id = static_cast<uint32_t>(vp.size());
                for (int k = 0; k < 3; k++) {
                    pos.push_back(m->positions[3 * static_cast<size_t>(vtx) + static_cast<size_t>(k)]);
                    nrm.push_back(n[k]);
                }
                vp.push_back(p);
            }
            idx[3 * t + static_cast<size_t>(c)] = *id;
        }
    }
    // commit (all allocations first, so a failure leaves the mesh as it was)
    size_t nvtx = pos.size() / 3;
    float *np = c_alloc<float>(pos.size());
    float *nn = static_cast<float *>(std::calloc(nrm.size() ? nrm.size() : 1, sizeof(float)));
    int *nvp = static_cast<int *>(std::calloc(nvtx ? nvtx : 1, sizeof(int)));
    if (!nn || !nvp) {
        std::free(np);
        std::free(nn);
        std::free(nvp);
        throw std::bad_alloc();
    }
    std::memcpy(np, pos.data(), pos.size() * sizeof(float));
    std::memcpy(nn, nrm.data(), nrm.size() * sizeof(float));
    std::memcpy(nvp, vp.data(), vp.size() * sizeof(int));
    std::memcpy(m->indices, idx.data(), idx.size() * sizeof(uint32_t));
    std::free(m->positions);
    std::free(m->normals);
    std::free(m->vertex_position);
    m->positions = np;
    m->normals = nn;
    m->vertex_position = nvp;
    m->vertex_count = static_cast<int>(nvtx);
    std::memset(m->triangle_normals, 1, T);
    build_runs(m);
    return 0;
}

void set_material(lux_context *ctx, const lux_obj_material *mat)
{
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT, mat->ambient);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_DIFFUSE, mat->diffuse);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, mat->specular);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_EMISSION, mat->emission);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, mat->shininess);
}

struct SavedMaterial {
    float c[2][4][4];
    float shininess[2];
};

const lux_enum material_colors[4] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION};

void save_material(lux_context *ctx, SavedMaterial *s)
{
    const lux_enum faces[2] = {LUX_FRONT, LUX_BACK};
    for (int f = 0; f < 2; f++) {
        for (int k = 0; k < 4; k++)
            lux_get_materialfv(ctx, faces[f], material_colors[k], s->c[f][k]);
        lux_get_materialfv(ctx, faces[f], LUX_SHININESS, &s->shininess[f]);
    }
}

void restore_material(lux_context *ctx, const SavedMaterial *s)
{
    const lux_enum faces[2] = {LUX_FRONT, LUX_BACK};
    for (int f = 0; f < 2; f++) {
        for (int k = 0; k < 4; k++)
            lux_materialfv(ctx, faces[f], material_colors[k], s->c[f][k]);
        lux_materialf(ctx, faces[f], LUX_SHININESS, s->shininess[f]);
    }
}

}  // namespace

extern "C" {

int lux_obj_load_flags(const char *path, unsigned flags, lux_obj_mesh **mesh, char *err,
                       size_t err_size)
{
    if (mesh)
        *mesh = nullptr;
    if (!path || !mesh) {
        if (err && err_size)
            std::snprintf(err, err_size, "lux_obj_load: null argument");
        return -1;
    }
    try {
        std::string text;
        LoadError e;
        if (!read_file(path, &text, &e)) {
            set_err(err, err_size, path, e);
            return -1;
        }
        std::string dir = dir_of(path);
        return load(text.data(), text.size(), path, (flags & LUX_OBJ_MTL) ? dir.c_str() : nullptr,
                    mesh, err, err_size);
    } catch (const std::exception &x) {
        if (err && err_size)
            std::snprintf(err, err_size, "%s: out of memory (%s)", path, x.what());
        return -1;
    }
}

int lux_obj_load(const char *path, lux_obj_mesh **mesh, char *err, size_t err_size)
{
    return lux_obj_load_flags(path, LUX_OBJ_MTL, mesh, err, err_size);
}

int lux_obj_load_memory(const char *data, size_t size, const char *name, const char *mtl_dir,
                        lux_obj_mesh **mesh, char *err, size_t err_size)
{
    if (mesh)
        *mesh = nullptr;
    if ((!data && size) || !mesh) {
        if (err && err_size)
            std::snprintf(err, err_size, "lux_obj_load_memory: null argument");
        return -1;
    }
    if (!name)
        name = "(memory)";
    try {
        return load(data ? data : "", size, name, mtl_dir, mesh, err, err_size);
    } catch (const std::exception &x) {
        if (err && err_size)
            std::snprintf(err, err_size, "%s: out of memory (%s)", name, x.what());
        return -1;
    }
}

void lux_obj_free(lux_obj_mesh *mesh)
{
    if (!mesh)
        return;
    std::free(mesh->positions);
    std::free(mesh->normals);
    std::free(mesh->indices);
    std::free(mesh->triangle_material);
    std::free(mesh->triangle_normals);
    std::free(mesh->materials);
    std::free(mesh->warnings);
    std::free(mesh->vertex_position);
    std::free(mesh->runs);
    std::free(mesh);
}

int lux_obj_smooth_normals(lux_obj_mesh *mesh, float crease_degrees, char *err, size_t err_size)
{
    if (!mesh || std::isnan(crease_degrees)) {
        if (err && err_size)
            std::snprintf(err, err_size, "lux_obj_smooth_normals: %s",
                          mesh ? "crease angle is not a number" : "null mesh");
        return -1;
    }
    try {
        return smooth(mesh, crease_degrees, err, err_size);
    } catch (const std::exception &) {
        if (err && err_size)
            std::snprintf(err, err_size, "smooth normals: out of memory");
        return -1;
    }
}

void lux_obj_draw(lux_context *ctx, const lux_obj_mesh *mesh, unsigned flags)
{
    if (!ctx || !mesh || mesh->triangle_count <= 0)
        return;
    const bool mtl = (flags & LUX_OBJ_MTL) && mesh->material_count > 0;
    SavedMaterial saved;
    if (mtl)
        save_material(ctx, &saved);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, mesh->positions);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    if (mesh->normals)
        lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, mesh->normals);
    int current = -1;  // the material set now: -1 = the caller's
    int normals_on = 0;
    // the loader's runs; a mesh made without them (by hand) has its runs found now
    const lux_obj_run *runs = mesh->runs;
    int run_count = mesh->run_count;
    std::vector<lux_obj_run> found;
    if (run_count <= 0 || !runs) {
        try {
            found = runs_of(mesh);
        } catch (const std::exception &) {
            return;  // out of memory: nothing drawn
        }
        runs = found.data();
        run_count = static_cast<int>(found.size());
    }
    // a draw per run, or per runs that differ only in a material that is not set
    for (int r = 0; r < run_count;) {
        const lux_obj_run *run = &runs[r];
        int mat = run->material, count = run->count;
        unsigned char nk = run->normals;
        uint32_t lo = run->min_index, hi = run->max_index;
        for (r++; r < run_count && runs[r].normals == nk && (!mtl || runs[r].material == mat); r++) {
            count += runs[r].count;
            lo = runs[r].min_index < lo ? runs[r].min_index : lo;
            hi = runs[r].max_index > hi ? runs[r].max_index : hi;
        }
        if (mtl && mat != current) {
            if (mat >= 0)
                set_material(ctx, &mesh->materials[mat]);
            else
                restore_material(ctx, &saved);
            current = mat;
        }
        if (nk && !normals_on) {
            lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
            normals_on = 1;
        } else if (!nk && normals_on) {
            lux_disable_client_state(ctx, LUX_NORMAL_ARRAY);
            normals_on = 0;
        }
        // the run's index range is known: lux need not search the list for it
        lux_draw_range_elements(ctx, LUX_TRIANGLES, lo, hi, 3 * count, LUX_UNSIGNED_INT,
                                mesh->indices + 3 * static_cast<size_t>(run->first));
    }
    lux_disable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_disable_client_state(ctx, LUX_VERTEX_ARRAY);
    if (mtl && current != -1)
        restore_material(ctx, &saved);
}

}  // extern "C"
