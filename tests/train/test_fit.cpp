// nvd-train's fit, resume and export on a tiny network and the toy patch set: the loss goes
// down, a resumed run is bit-identical to an uninterrupted one, and the exported weight file
// run by net's CPU reference gives libtorch's probabilities.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/npy.h"
#include "net/backend.h"
#include "net/folded.h"
#include "net/weights.h"
#include "train/checkpoint.h"
#include "train/torch_device.h"
#include "train/torch_unet.h"
#include "train/toy_patches.h"
#include "train/trainer.h"

namespace nvd::train {
namespace {

namespace fs = std::filesystem;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nvd_trainer_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    writeToyDataset(data().string(), 2, 1, 4, 3);  // 8 train and 4 val patches
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path data() const { return dir_ / "data"; }
  FitOptions tinyFit(const std::string& run, int64_t steps) const {
    FitOptions o;
    o.data_dir = data().string();
    o.run_dir = (dir_ / run).string();
    o.width = 2;
    o.batch = 2;
    o.steps = steps;
    o.val_every = 4;
    o.checkpoint_every = 3;
    o.seed = 5;
    // One libtorch thread: on a loaded machine, two threads spin at every barrier while one of
    // them waits for a core, which made these tests 10x slower (measured under ctest).
    o.threads = 1;
    return o;
  }
  // Column `column` of every row of a run's CSV.
  std::vector<std::string> csvColumn(const std::string& run, const std::string& file, int column) const {
    std::ifstream in(dir_ / run / file);
    std::vector<std::string> values;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::stringstream fields(line);
      std::string field;
      for (int c = 0; c <= column; ++c) std::getline(fields, field, ',');
      values.push_back(field);
    }
    return values;
  }

  fs::path dir_;
};

TEST(TorchUNet, WeightsRoundTripByName) {
  net::UNetArchitecture arch;
  arch.base_width = 2;
  arch.depth = 3;
  const net::UNetWeights weights = net::randomUNetWeights(arch, 17);
  UNet3D model(arch);
  loadUNetWeights(model, weights);
  const net::UNetWeights back = saveUNetWeights(model);
  ASSERT_EQ(back.tensors.size(), weights.tensors.size());
  for (size_t t = 0; t < weights.tensors.size(); ++t) {
    EXPECT_EQ(back.tensors[t].name, weights.tensors[t].name);
    EXPECT_EQ(back.tensors[t].shape, weights.tensors[t].shape);
    EXPECT_EQ(back.tensors[t].values, weights.tensors[t].values) << weights.tensors[t].name;
  }
  net::UNetArchitecture other = arch;
  other.base_width = 4;
  EXPECT_THROW(loadUNetWeights(model, net::randomUNetWeights(other, 1)), Error);
}

TEST_F(TrainerTest, ShortFitLowersTheLoss) {
  FitOptions o = tinyFit("run", 30);
  o.learning_rate = 3e-3;  // a few dozen steps must show it; the default 1e-4 is for long runs
  o.val_every = 0;
  o.checkpoint_every = 0;
  std::ostringstream log;
  EXPECT_EQ(runFit(o, log).step, 30);
  const std::vector<std::string> losses = csvColumn("run", "train.csv", 2);
  ASSERT_EQ(losses.size(), 30u);
  double first = 0.0, last = 0.0;
  for (int n = 0; n < 6; ++n)
    first += std::stod(losses[size_t(n)]), last += std::stod(losses[losses.size() - 1 - size_t(n)]);
  EXPECT_LT(last, 0.85 * first) << log.str();
}

TEST_F(TrainerTest, ResumeContinuesBitIdentically) {
  std::ostringstream log;
  // Checkpoints every 3 steps, validations every 4: the resumed run stops between both.
  runFit(tinyFit("straight", 8), log);
  EXPECT_EQ(runFit(tinyFit("resumed", 5), log).step, 5);
  // Rows a killed run wrote after its last checkpoint are dropped on resume.
  std::ofstream(dir_ / "resumed" / "train.csv", std::ios::app) << "6,99.0,0.5,1.0\n";
  std::ofstream(dir_ / "resumed" / "val.csv", std::ios::app) << "6,4,1,1,0.5,1,1,1,1,1,1,1\n";
  // The rerun names only what a job script would: the rest comes from the checkpoint.
  FitOptions rerun;
  rerun.data_dir = data().string();
  rerun.run_dir = (dir_ / "resumed").string();
  rerun.steps = 8;
  rerun.threads = 1;
  EXPECT_EQ(runFit(rerun, log).step, 8);
  EXPECT_NE(log.str().find("resuming"), std::string::npos) << log.str();

  const LoadedRun straight = readRunFile((dir_ / "straight" / "checkpoint.pt").string(), true);
  const LoadedRun resumed = readRunFile((dir_ / "resumed" / "checkpoint.pt").string(), true);
  EXPECT_EQ(straight.state.step, 8);
  EXPECT_EQ(straight.state.sampler, resumed.state.sampler);
  const auto a = straight.model->named_parameters(), b = resumed.model->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (size_t p = 0; p < a.size(); ++p) EXPECT_TRUE(torch::equal(a[p].value(), b[p].value())) << a[p].key();
  const auto abuf = straight.model->named_buffers(), bbuf = resumed.model->named_buffers();
  for (size_t p = 0; p < abuf.size(); ++p) EXPECT_TRUE(torch::equal(abuf[p].value(), bbuf[p].value())) << abuf[p].key();
  // Adam's moments too: the next step would differ otherwise.
  // libtorch keys Adam's state by the address of the parameter's TensorImpl.
  auto stateOf = [](const LoadedRun& run, const torch::Tensor& parameter) -> const torch::optim::AdamParamState& {
    std::ostringstream key;
    key << parameter.unsafeGetTensorImpl();
    return static_cast<const torch::optim::AdamParamState&>(*run.optimizer->state().at(key.str()));
  };
  const auto& pa = straight.optimizer->param_groups()[0].params();
  const auto& pb = resumed.optimizer->param_groups()[0].params();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t p = 0; p < pa.size(); ++p) {
    const auto &x = stateOf(straight, pa[p]), &y = stateOf(resumed, pb[p]);
    EXPECT_EQ(x.step(), 8);
    EXPECT_EQ(x.step(), y.step());
    EXPECT_TRUE(torch::equal(x.exp_avg(), y.exp_avg()));
    EXPECT_TRUE(torch::equal(x.exp_avg_sq(), y.exp_avg_sq()));
  }
  // The logs agree row for row (seconds and patches/s aside).
  EXPECT_EQ(csvColumn("straight", "train.csv", 0), csvColumn("resumed", "train.csv", 0));
  EXPECT_EQ(csvColumn("straight", "train.csv", 2), csvColumn("resumed", "train.csv", 2));
  EXPECT_EQ(csvColumn("straight", "val.csv", 7), csvColumn("resumed", "val.csv", 7));
  EXPECT_EQ(csvColumn("straight", "val.csv", 0), (std::vector<std::string>{"4", "8"}));
}

TEST_F(TrainerTest, RefusesToResumeWithOtherArchitecture) {
  std::ostringstream log;
  runFit(tinyFit("run", 1), log);
  FitOptions other = tinyFit("run", 2);
  other.width = 4;
  try {
    runFit(other, log);
    FAIL() << "resumed with another width";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--width 4 disagrees"), std::string::npos) << e.what();
  }
  other.width.reset();  // unset: the checkpoint's width
  EXPECT_EQ(runFit(other, log).step, 2);
}

// --init: a new run starts from a weight file (the shipped network, say) with its architecture:
// before any step the run's network is that file, tensor for tensor; --init on a run that
// already has a checkpoint, or with a contradicting --width, is a one-line error.
TEST_F(TrainerTest, InitStartsANewRunFromAWeightFile) {
  std::ostringstream log;
  FitOptions first = tinyFit("first", 4);
  first.learning_rate = 3e-3;
  runFit(first, log);
  ExportOptions e;
  e.run_dir = (dir_ / "first").string();
  e.which = "last";
  e.out = (dir_ / "first.nvdw").string();
  e.threads = 1;
  runExport(e, log);
  const net::UNetWeights source = net::readUNetWeights(e.out);

  FitOptions second = tinyFit("second", 0);
  second.width.reset();  // taken from the file
  second.init_weights = e.out;
  second.seed = 99;  // another seed: the weights must come from the file, not the generator
  EXPECT_EQ(runFit(second, log).step, 0);
  e.run_dir = (dir_ / "second").string();
  e.out = (dir_ / "second.nvdw").string();
  runExport(e, log);
  const net::UNetWeights started = net::readUNetWeights(e.out);
  EXPECT_EQ(started.architecture, source.architecture);
  ASSERT_EQ(started.tensors.size(), source.tensors.size());
  for (size_t t = 0; t < source.tensors.size(); ++t) {
    EXPECT_EQ(started.tensors[t].name, source.tensors[t].name);
    EXPECT_EQ(started.tensors[t].values, source.tensors[t].values) << source.tensors[t].name;
  }
  // It trains on from there, resumed like any run.
  FitOptions more = second;
  more.init_weights.clear();
  more.steps = 2;
  EXPECT_EQ(runFit(more, log).step, 2);

  more.init_weights = (dir_ / "first.nvdw").string();  // the run now holds a checkpoint
  EXPECT_THROW(runFit(more, log), Error);
  FitOptions wrong = tinyFit("third", 1);
  wrong.width = 4;
  wrong.init_weights = (dir_ / "first.nvdw").string();
  try {
    runFit(wrong, log);
    ADD_FAILURE() << "a contradicting --width was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("--init"), std::string::npos) << error.what();
  }
}

TEST_F(TrainerTest, MissingDataFolderIsOneLineError) {
  FitOptions o = tinyFit("run", 1);
  o.data_dir = (dir_ / "nowhere").string();
  std::ostringstream log;
  try {
    runFit(o, log);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "data folder " + o.data_dir + " does not exist");
  }
}

TEST_F(TrainerTest, ExportMatchesCpuReferenceAndEvaluateMatchesValidation) {
  std::ostringstream log;
  FitOptions o = tinyFit("run", 8);
  o.learning_rate = 3e-3;  // move the BN statistics and weights well away from their start
  runFit(o, log);
  ExportOptions e;
  e.run_dir = (dir_ / "run").string();
  e.which = "best";
  e.out = (dir_ / "net.nvdw").string();
  e.parity = (dir_ / "parity").string();
  e.parity_patches = 3;
  runExport(e, log);

  const net::UNetWeights weights = net::readUNetWeights(e.out);
  EXPECT_EQ(weights.architecture.base_width, 2);
  const io::NpyArray inputs = io::readNpy((dir_ / "parity" / "inputs.npy").string());
  const io::NpyArray probabilities = io::readNpy((dir_ / "parity" / "probabilities.npy").string());
  ASSERT_EQ(inputs.shape, (std::vector<size_t>{3, 4, 32, 32, 32}));
  ASSERT_EQ(probabilities.shape, (std::vector<size_t>{3, 1, 32, 32, 32}));
  net::CpuReferenceBackend cpu(net::foldBatchNorm(weights));
  const std::vector<float> in = inputs.asFloat(), expected = probabilities.asFloat();
  std::vector<float> logits(expected.size());
  cpu.forward(in.data(), 3, logits.data());
  double worst = 0.0, spread = 0.0;
  for (size_t v = 0; v < logits.size(); ++v) {
    const double p = 1.0 / (1.0 + std::exp(-double(logits[v])));
    worst = std::max(worst, std::abs(p - double(expected[v])));
    spread = std::max(spread, std::abs(double(expected[v]) - double(expected[0])));
  }
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(spread, 1e-3);  // the network is not constant, so the comparison means something

  // evaluate on the exported file reproduces the validation row of the best step (same batch).
  const LoadedRun best = readRunFile((dir_ / "run" / "best.pt").string(), false);
  const ValidationReport report = runEvaluate(e.out, (data() / "val").string(), 2, 1);
  std::ifstream val_csv(dir_ / "run" / "val.csv");
  std::string line, best_row;
  while (std::getline(val_csv, line))
    if (line.rfind(std::to_string(best.state.best_step) + ",", 0) == 0) best_row = line;
  EXPECT_EQ(validationCsvRow(best.state.best_step, report), best_row);
  EXPECT_EQ(report.patches, 4);

  e.which = "last";
  e.parity.clear();
  runExport(e, log);
  EXPECT_EQ(net::readUNetWeights(e.out).architecture, weights.architecture);
}

// --distance-scale s feeds the network s*d and nothing else: a stem whose d weights are
// multiplied by 2 and given d/2 is the same network (both scalings are exact in binary), so
// every figure matches; the band and the rule's figures never see the scale.
TEST_F(TrainerTest, EvaluateDistanceScaleReachesOnlyTheNetworksInput) {
  const net::UNetArchitecture arch{4, 2, 4, 1};
  net::UNetWeights weights = net::randomUNetWeights(arch, 9);
  const std::string plain = (dir_ / "plain.nvdw").string(), doubled = (dir_ / "doubled.nvdw").string();
  net::writeUNetWeights(plain, weights);
  net::Tensor& stem = weights.get("conv1.0.weight");  // [B, 4, 1, 1, 1]: input channel fastest
  for (size_t v = 0; v < stem.values.size(); v += 4) stem.values[v] *= 2.f;
  net::writeUNetWeights(doubled, weights);
  const std::string val = (data() / "val").string();
  const ValidationReport reference = runEvaluate(plain, val, 2, 1);
  const ValidationReport halved = runEvaluate(doubled, val, 2, 1, 0.5f);
  EXPECT_EQ(validationCsvRow(0, halved), validationCsvRow(0, reference));
  const ValidationReport scaled = runEvaluate(plain, val, 2, 1, 0.5f);
  EXPECT_EQ(scaled.band_voxels, reference.band_voxels);
  EXPECT_EQ(scaled.band_boundary, reference.band_boundary);
  EXPECT_EQ(scaled.analytic.true_positives, reference.analytic.true_positives);
  EXPECT_NE(scaled.loss, reference.loss);  // the plain network does see the halved d
  EXPECT_THROW(runEvaluate(plain, val, 2, 1, 0.f), Error);
  EXPECT_THROW(runEvaluate(plain, val, 2, 1, std::nanf("")), Error);
}

// The device is chosen at run time, so one trainer serves Debian's CPU libtorch and a CUDA one.
TEST(TrainingDevice, AutoIsCudaOnlyWhereLibtorchSeesOne) {
  const bool cuda = torch::cuda::is_available();
  EXPECT_TRUE(trainingDevice("cpu").is_cpu());
  EXPECT_EQ(trainingDevice("auto").is_cuda(), cuda);
  if (cuda)
    EXPECT_TRUE(trainingDevice("cuda").is_cuda());
  else
    EXPECT_THROW(trainingDevice("cuda"), Error);
  EXPECT_THROW(trainingDevice("gpu"), Error);
  EXPECT_EQ(describeDevice(torch::kCPU), "cpu");
}

}  // namespace
}  // namespace nvd::train
