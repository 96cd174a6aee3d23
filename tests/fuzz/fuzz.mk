# fuzz.mk: the build and the run behind `make fuzz` (GNU make; Makefile.am
# calls it with the sources, the flags configure found and the settings).
#
# The sources are compiled again with clang into $(FUZZ_DIR)/obj/, with
# AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage,
# against a config.h without MPI; each target of FUZZ_TARGETS links
# tests/fuzz/libfuzzer.c as $(FUZZ_DIR)/fuzz_TARGET.  The run copies
# tests/fuzz/corpus/TARGET/ into $(FUZZ_DIR)/corpus/TARGET/ (new inputs
# stay there, across runs) and fuzzes it for FUZZ_SECONDS; failures go to
# $(FUZZ_DIR)/artifacts/TARGET/ and make the run fail after every target
# has had its turn.
#
# figure_input runs without libFuzzer's leak check after each input: the
# font and Pango caches grow with every new text drawn, which makes each
# input look like a leak and ten times slower to run.  LeakSanitizer
# still checks at the exit (a leak then fails the run without naming its
# input), and tests/test_fuzz checks every case of its own.

FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 20
CLANG ?= clang
srcdir ?= .

SAN := -fsanitize=address,undefined -fno-sanitize-recover=undefined
FUZZ_CC := $(CLANG) -std=gnu11 -g -O1 -fno-omit-frame-pointer -pthread $(SAN)
FUZZ_INCLUDES := -I$(FUZZ_DIR) -I$(srcdir) $(FUZZ_CFLAGS)

srcs := $(filter %.c,$(FUZZ_SOURCES)) tests/fuzz/targets.c
objs := $(patsubst %.c,$(FUZZ_DIR)/obj/%.o,$(srcs))
bins := $(patsubst %,$(FUZZ_DIR)/fuzz_%,$(FUZZ_TARGETS))

.PHONY: fuzz fuzz-binaries
.DELETE_ON_ERROR:
# the objects are kept between runs (not intermediate files)
.SECONDARY: $(objs)

fuzz-binaries: $(bins)

# The configured config.h, MPI left out (Open MPI leaks at MPI_Init).
$(FUZZ_DIR)/config.h: config.h
	@mkdir -p $(@D)
	sed '/HAVE_MPI/d' $< > $@

$(FUZZ_DIR)/obj/%.o: $(srcdir)/%.c $(FUZZ_DIR)/config.h
	@mkdir -p $(@D)
	$(FUZZ_CC) -fsanitize=fuzzer-no-link -MMD -MP $(FUZZ_INCLUDES) -c $< -o $@

-include $(objs:.o=.d)

$(FUZZ_DIR)/fuzz_%: $(srcdir)/tests/fuzz/libfuzzer.c $(objs)
	$(FUZZ_CC) -fsanitize=fuzzer -DFUZZ_TARGET=fuzz_$* $(FUZZ_INCLUDES) $^ \
	  $(FUZZ_LIBS) -lm -o $@

# Every target for FUZZ_SECONDS; the failed ones named at the end.
fuzz: fuzz-binaries
	@failed=; \
	for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$t $(FUZZ_DIR)/artifacts/$$t; \
	  cp $(srcdir)/tests/fuzz/corpus/$$t/* $(FUZZ_DIR)/corpus/$$t/; \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  leaks=1; \
	  case $$t in figure_input) leaks=0 ;; esac; \
	  LSAN_OPTIONS='suppressions=$(LSAN_SUPP):print_suppressions=0' \
	  UBSAN_OPTIONS=print_stacktrace=1 \
	  $(FUZZ_DIR)/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=512 \
	    -timeout=10 -detect_leaks=$$leaks -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_DIR)/artifacts/$$t/ \
	    $(FUZZ_DIR)/corpus/$$t > $(FUZZ_DIR)/$$t.log 2>&1; \
	  rc=$$?; \
	  grep -E '^#[0-9]+[[:space:]]+DONE|^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::peak_rss_mb' \
	    $(FUZZ_DIR)/$$t.log | sed 's/^/   /'; \
	  if [ $$rc -ne 0 ]; then \
	    failed="$$failed $$t"; \
	    grep -E '^==[0-9]+==ERROR|SUMMARY|^ *#[0-3] |^artifact_prefix|Test unit written' \
	      $(FUZZ_DIR)/$$t.log | head -n 20 | sed 's/^/   /'; \
	    echo "   $$t FAILED (exit $$rc): see $(FUZZ_DIR)/$$t.log"; \
	  fi; \
	done; \
	if [ -n "$$failed" ]; then \
	  echo "make fuzz: failed:$$failed; inputs in $(FUZZ_DIR)/artifacts/"; \
	  ls -l $(FUZZ_DIR)/artifacts/*/ 2>/dev/null; \
	  exit 1; \
	fi; \
	echo "make fuzz: $(words $(FUZZ_TARGETS)) targets, $(FUZZ_SECONDS) s each, no failure"
