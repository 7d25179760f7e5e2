/* classic_gl: an OpenGL 1.x program, as the course writes them, running on lux through <lux/gl.h>.
 *
 *   build/examples/classic_gl [-o OUT.png]      (default classic_gl.png)
 *
 * A lit sphere (quad strips, glBegin/glEnd, normals by inspection: radially out) beside a cube
 * (quads, normals parallel to the axes), two lights, two materials. Only main() knows about lux:
 * it creates the context, makes it current and writes the PNG; display() is plain GL.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/gl.h"
#include "lux/png.h"

#define WIDTH 640
#define HEIGHT 480

/* Degree-based trigonometry, as the course's examples use it */
#define Cos(th) cos(3.14159265358979323846 / 180 * (th))
#define Sin(th) sin(3.14159265358979323846 / 180 * (th))

/* A point of the unit sphere at longitude th, latitude ph: its own normal. */
static void Vertex(double th, double ph)
{
    double x = Sin(th) * Cos(ph), y = Cos(th) * Cos(ph), z = Sin(ph);
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
}

/* A sphere of radius r at (x, y, z), from latitude bands of quad strips. */
static void ball(double x, double y, double z, double r)
{
    const int inc = 10;
    int th, ph;
    glPushMatrix();
    glTranslated(x, y, z);
    glScaled(r, r, r);
    for (ph = -90; ph < 90; ph += inc) {
        glBegin(GL_QUAD_STRIP);
        for (th = 0; th <= 360; th += inc) {
            Vertex(th, ph);
            Vertex(th, ph + inc);
        }
        glEnd();
    }
    glPopMatrix();
}

/* A cube of edge 2 s at (x, y, z), turned by th degrees about y. */
static void cube(double x, double y, double z, double s, double th)
{
    glPushMatrix();
    glTranslated(x, y, z);
    glRotated(th, 0, 1, 0);
    glScaled(s, s, s);
    glBegin(GL_QUADS);
    /* front */
    glNormal3f(0, 0, 1);
    glVertex3f(-1, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(-1, 1, 1);
    /* back */
    glNormal3f(0, 0, -1);
    glVertex3f(1, -1, -1); glVertex3f(-1, -1, -1); glVertex3f(-1, 1, -1); glVertex3f(1, 1, -1);
    /* right */
    glNormal3f(1, 0, 0);
    glVertex3f(1, -1, 1); glVertex3f(1, -1, -1); glVertex3f(1, 1, -1); glVertex3f(1, 1, 1);
    /* left */
    glNormal3f(-1, 0, 0);
    glVertex3f(-1, -1, -1); glVertex3f(-1, -1, 1); glVertex3f(-1, 1, 1); glVertex3f(-1, 1, -1);
    /* top */
    glNormal3f(0, 1, 0);
    glVertex3f(-1, 1, 1); glVertex3f(1, 1, 1); glVertex3f(1, 1, -1); glVertex3f(-1, 1, -1);
    /* bottom */
    glNormal3f(0, -1, 0);
    glVertex3f(-1, -1, -1); glVertex3f(1, -1, -1); glVertex3f(1, -1, 1); glVertex3f(-1, -1, 1);
    glEnd();
    glPopMatrix();
}

static void display(void)
{
    const float ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    const float white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float blue[] = {0.3f, 0.4f, 0.9f, 1.0f};
    const float none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float pos0[] = {-3.0f, 4.0f, 5.0f, 1.0f};   /* a point light, upper left front */
    const float pos1[] = {1.0f, 0.5f, 0.5f, 0.0f};    /* a directional fill light from the right */
    const float red_plastic[] = {0.8f, 0.1f, 0.1f, 1.0f};
    const float gold_ambient[] = {0.25f, 0.2f, 0.07f, 1.0f};
    const float gold_diffuse[] = {0.75f, 0.6f, 0.23f, 1.0f};
    const float gold_specular[] = {0.63f, 0.56f, 0.37f, 1.0f};

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)WIDTH / HEIGHT, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0);

    /* lights: set after the view, so their positions are in world space */
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);   /* the scaled sphere and cube: keep normals unit length */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, none);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);

    /* red plastic: diffuse colour, white specular */
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red_plastic);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32);
    ball(-1.2, 0, 0, 1.0);

    /* gold metal: low diffuse, coloured specular */
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, gold_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, gold_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, gold_specular);
    glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 51);
    cube(1.4, 0, 0, 0.7, 30);

    glFinish();
}

int main(int argc, char **argv)
{
    const char *out = "classic_gl.png";
    lux_desc desc;
    lux_context *ctx;
    void *mem, *color, *depth;
    char err[256];
    lux_status st;
    GLenum e;
    int i;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else {
            fprintf(stderr, "usage: %s [-o OUT.png]\n", argv[0]);
            return 2;
        }
    }
    memset(&desc, 0, sizeof desc);
    desc.width = WIDTH;
    desc.height = HEIGHT;
    desc.format = LUX_RGBA8888;
    mem = malloc(lux_context_size());
    color = malloc(lux_color_buffer_size(&desc));
    depth = malloc(lux_depth_buffer_size(&desc));
    if (!mem || !color || !depth) {
        fprintf(stderr, "classic_gl: out of memory\n");
        return 1;
    }
    desc.color = color;
    desc.depth = depth;
    st = lux_init(&ctx, mem, lux_context_size(), &desc);
    if (st != LUX_OK) {
        fprintf(stderr, "classic_gl: lux_init: %s\n", lux_status_string(st));
        return 1;
    }
    luxgl_make_current(ctx);
    display();
    e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "classic_gl: GL error: %s\n", lux_error_string(e));
        return 1;
    }
    if (lux_png_write(out, LUX_RGBA8888, color, 0, WIDTH, HEIGHT, err, sizeof err) != 0) {
        fprintf(stderr, "classic_gl: %s\n", err);
        return 1;
    }
    luxgl_make_current(NULL);
    free(depth);
    free(color);
    free(mem);
    printf("classic_gl: wrote %s\n", out);
    return 0;
}
