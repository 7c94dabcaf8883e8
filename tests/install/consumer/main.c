/* An external program using an installed pamesh the way README.md shows:
 * #include <pamesh/pam.h>, a capsule, its skeleton nodes queried then filled.
 * Built by tests/install/check_install.sh through find_package(pamesh) and
 * through pkg-config. Prints "nodes N" and exits 0 when every call works and
 * the header matches the library it runs with. */
#include <pamesh/pam.h>

#include <stdio.h>
#include <stdlib.h>

int main(void) {
    if (pam_version_number() != PAM_VERSION_NUMBER) {
        fprintf(stderr, "header is %d, library is %d (%s)\n", PAM_VERSION_NUMBER,
                pam_version_number(), pam_version());
        return 1;
    }
    pam_mesh* mesh = NULL;
    pam_capsule_options opts;
    pam_capsule_options_init(&opts);
    opts.rib_loops = 6;
    if (pam_mesh_create_capsule(&mesh, &opts) != PAM_OK) {
        fprintf(stderr, "%s\n", pam_last_error_message());
        return 1;
    }
    size_t nodes = 0;
    if (pam_skeleton_get_nodes(NULL, NULL, 0, &nodes, mesh) != PAM_OK || nodes == 0) {
        fprintf(stderr, "skeleton query: %s\n", pam_last_error_message());
        pam_mesh_destroy(mesh);
        return 1;
    }
    double* positions = malloc(3 * nodes * sizeof(double));
    uint8_t* kinds = malloc(nodes);
    size_t filled = 0;
    pam_status status = pam_skeleton_get_nodes(positions, kinds, nodes, &filled, mesh);
    free(positions);
    free(kinds);
    pam_mesh_destroy(mesh);
    /* A capsule's skeleton is a chain: one node per rib loop and two poles. */
    if (status != PAM_OK || filled != nodes || nodes != (size_t)opts.rib_loops + 2) {
        fprintf(stderr, "skeleton fill: %s\n", pam_last_error_message());
        return 1;
    }
    printf("nodes %zu\n", nodes);
    return 0;
}
