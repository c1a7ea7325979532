/*
 * cube_ref: the spinning cube rendered by real fixed-function OpenGL (Mesa, OSMesa), the way
 * the book's program draws it: the reshape's glOrtho, the display's glLoadIdentity and three
 * glRotatef, and colorcube's six glBegin(GL_POLYGON) with a glColor3fv per vertex. The
 * reference for spincube's offscreen pixels.
 *
 * usage: cube_ref W H THETA0 THETA1 THETA2 [R G B]   writes W*H RGBA bytes, top row first
 *
 * CUBE_VARIANT=sign|order|colour|aspect draws a deliberately wrong cube (negated angles,
 * rotations in the order z y x, one face's colours swapped, no aspect correction), for the
 * tests that show the pixel comparison catches such mistakes.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *variant = "";

static GLfloat vertices[8][3] = {{-1.0, -1.0, -1.0}, {1.0, -1.0, -1.0}, {1.0, 1.0, -1.0}, {-1.0, 1.0, -1.0},
                                 {-1.0, -1.0, 1.0},  {1.0, -1.0, 1.0},  {1.0, 1.0, 1.0},  {-1.0, 1.0, 1.0}};
static GLfloat colors[8][3] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 1.0, 0.0},
                               {0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 1.0, 1.0}, {0.0, 1.0, 1.0}};

static void polygon(int a, int b, int c, int d)
{
    glBegin(GL_POLYGON);
    glColor3fv(colors[a]);
    glVertex3fv(vertices[a]);
    glColor3fv(colors[b]);
    glVertex3fv(vertices[b]);
    glColor3fv(colors[c]);
    glVertex3fv(vertices[c]);
    glColor3fv(colors[d]);
    glVertex3fv(vertices[d]);
    glEnd();
}

static void colorcube(void)
{
    if (!strcmp(variant, "colour")) { /* the front face's colours turned by one vertex */
        GLfloat t[3];
        memcpy(t, colors[4], sizeof t);
        memcpy(colors[4], colors[5], sizeof t);
        memcpy(colors[5], colors[6], sizeof t);
        memcpy(colors[6], colors[7], sizeof t);
        memcpy(colors[7], t, sizeof t);
    }
    polygon(0, 3, 2, 1);
    polygon(2, 3, 7, 6);
    polygon(0, 4, 7, 3);
    polygon(1, 2, 6, 5);
    polygon(4, 5, 6, 7);
    polygon(0, 1, 5, 4);
}

static void myReshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (!strcmp(variant, "aspect"))
        glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
    else if (w <= h)
        glOrtho(-2.0, 2.0, -2.0 * (GLfloat)h / (GLfloat)w, 2.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-2.0 * (GLfloat)w / (GLfloat)h, 2.0 * (GLfloat)w / (GLfloat)h, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    if (argc != 6 && argc != 9) {
        fprintf(stderr, "usage: cube_ref W H THETA0 THETA1 THETA2 [R G B]\n");
        return 2;
    }
    if (getenv("CUBE_VARIANT"))
        variant = getenv("CUBE_VARIANT");
    int w = atoi(argv[1]), h = atoi(argv[2]);
    GLfloat theta[3] = {strtof(argv[3], NULL), strtof(argv[4], NULL), strtof(argv[5], NULL)};
    GLfloat bg[3] = {1.0, 1.0, 1.0};
    if (argc == 9)
        for (int i = 0; i < 3; i++)
            bg[i] = strtof(argv[6 + i], NULL);
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) {
        fprintf(stderr, "cube_ref: bad size\n");
        return 2;
    }
    unsigned char *pixels = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cube_ref: cannot create an OSMesa context\n");
        return 3;
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0); /* rows top first */

    myReshape(w, h);
    glEnable(GL_DEPTH_TEST);
    glClearColor(bg[0], bg[1], bg[2], 1.0);

    /* display() */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    if (!strcmp(variant, "sign")) {
        glRotatef(-theta[0], 1.0, 0.0, 0.0);
        glRotatef(-theta[1], 0.0, 1.0, 0.0);
        glRotatef(-theta[2], 0.0, 0.0, 1.0);
    } else if (!strcmp(variant, "order")) {
        glRotatef(theta[2], 0.0, 0.0, 1.0);
        glRotatef(theta[1], 0.0, 1.0, 0.0);
        glRotatef(theta[0], 1.0, 0.0, 0.0);
    } else {
        glRotatef(theta[0], 1.0, 0.0, 0.0);
        glRotatef(theta[1], 0.0, 1.0, 0.0);
        glRotatef(theta[2], 0.0, 0.0, 1.0);
    }
    colorcube();
    glFinish();

    fwrite(pixels, 4, (size_t)w * h, stdout);
    OSMesaDestroyContext(ctx);
    free(pixels);
    return 0;
}
