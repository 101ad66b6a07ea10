/* A qemu-user plugin that counts the guest instructions a program executes, over all its
 * threads, and writes the total to a file when the program exits (scripts/pi-cpu: arm64
 * instructions per second of data, for the Pi's CPU estimate). Built against the installed
 * qemu's own plugin header.
 *   qemu-aarch64 -plugin ./libqemu_instruction_count.so,outfile=FILE PROGRAM ARGS... */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <qemu-plugin.h>

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

static uint64_t executed; /* every thread adds to it: atomically, unlike the inline op */
static const char* outfile = "instructions.txt";

static void on_block_executed(unsigned int vcpu_index, void* block_instructions) {
  (void)vcpu_index;
  __atomic_fetch_add(&executed, (uint64_t)(uintptr_t)block_instructions, __ATOMIC_RELAXED);
}

static void on_block_translated(qemu_plugin_id_t id, struct qemu_plugin_tb* block) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_cb(block, on_block_executed, QEMU_PLUGIN_CB_NO_REGS,
                                       (void*)(uintptr_t)qemu_plugin_tb_n_insns(block));
}

static void on_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  FILE* f = fopen(outfile, "w");
  if (!f) {
    qemu_plugin_outs("qemu_instruction_count: cannot write the count\n");
    return;
  }
  fprintf(f, "%" PRIu64 "\n", __atomic_load_n(&executed, __ATOMIC_RELAXED));
  fclose(f);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info,
                                           int argc, char** argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "outfile=", 8) == 0) {
      outfile = argv[i] + 8;
    } else {
      fprintf(stderr, "qemu_instruction_count: unknown argument '%s' (outfile=FILE)\n", argv[i]);
      return 1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_block_translated);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
