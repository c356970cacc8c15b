#include "train/checkpoint.h"

#include <filesystem>

#include "core/error.h"
#include "train/torch_device.h"

namespace nvd::train {

namespace {

constexpr int64_t kRunFileVersion = 1;

}  // namespace

void writeRunFile(const std::string& path, const UNet3D& model, const torch::optim::Adam* optimizer,
                  const RunState& state) {
  torch::serialize::OutputArchive archive;
  archive.write("nvd_train_run_file", c10::IValue(kRunFileVersion));
  archive.write("in_channels", c10::IValue(int64_t(state.architecture.input_channels)));
  archive.write("base_width", c10::IValue(int64_t(state.architecture.base_width)));
  archive.write("depth", c10::IValue(int64_t(state.architecture.depth)));
  archive.write("out_channels", c10::IValue(int64_t(state.architecture.output_channels)));
  archive.write("step", c10::IValue(state.step));
  archive.write("seconds", c10::IValue(state.seconds));
  archive.write("batch", c10::IValue(int64_t(state.batch)));
  archive.write("learning_rate", c10::IValue(state.learning_rate));
  archive.write("val_every", c10::IValue(state.val_every));
  archive.write("checkpoint_every", c10::IValue(state.checkpoint_every));
  archive.write("best_f1", c10::IValue(state.best_f1));
  archive.write("best_step", c10::IValue(state.best_step));
  archive.write("sampler", c10::IValue(state.sampler));
  archive.write("data_dir", c10::IValue(state.data_dir));
  torch::serialize::OutputArchive model_archive;
  model->save(model_archive);
  archive.write("model", model_archive);
  if (optimizer) {
    torch::serialize::OutputArchive optimizer_archive;
    optimizer->save(optimizer_archive);
    archive.write("optimizer", optimizer_archive);
  }
  const std::string temporary = path + ".tmp";
  try {
    archive.save_to(temporary);
  } catch (const c10::Error& e) {
    throw Error("cannot write " + temporary + " (" + torchErrorText(e) + ")");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw Error("cannot rename " + temporary + " to " + path + " (" + error.message() + ")");
}

LoadedRun readRunFile(const std::string& path, bool with_optimizer, const torch::Device& device) {
  if (!std::filesystem::exists(path)) throw Error(path + " does not exist");
  LoadedRun run;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path, device);  // a run saved on a GPU reads on the CPU and back
    c10::IValue value;
    auto integer = [&](const char* key) {
      archive.read(key, value);
      return value.toInt();
    };
    auto real = [&](const char* key) {
      archive.read(key, value);
      return value.toDouble();
    };
    auto text = [&](const char* key) {
      archive.read(key, value);
      return value.toStringRef();
    };
    if (!archive.try_read("nvd_train_run_file", value) || !value.isInt())
      throw Error(path + ": not an nvd-train checkpoint");
    if (value.toInt() != kRunFileVersion)
      throw Error(path + ": checkpoint version " + std::to_string(value.toInt()) + ", this build reads " +
                  std::to_string(kRunFileVersion));
    RunState& s = run.state;
    s.architecture.input_channels = int(integer("in_channels"));
    s.architecture.base_width = int(integer("base_width"));
    s.architecture.depth = int(integer("depth"));
    s.architecture.output_channels = int(integer("out_channels"));
    s.architecture.validate(path);
    s.step = integer("step");
    s.seconds = real("seconds");
    s.batch = int(integer("batch"));
    s.learning_rate = real("learning_rate");
    s.val_every = integer("val_every");
    s.checkpoint_every = integer("checkpoint_every");
    s.best_f1 = real("best_f1");
    s.best_step = integer("best_step");
    s.sampler = text("sampler");
    s.data_dir = text("data_dir");
    run.model = UNet3D(s.architecture);
    run.model->to(device);  // before the optimizer takes its parameters
    torch::serialize::InputArchive model_archive;
    archive.read("model", model_archive);
    run.model->load(model_archive);
    if (with_optimizer) {
      torch::serialize::InputArchive optimizer_archive;
      if (!archive.try_read("optimizer", optimizer_archive))
        throw Error(path + ": holds no optimizer state (a best.pt is not a checkpoint to resume from)");
      run.optimizer =
          std::make_unique<torch::optim::Adam>(run.model->parameters(), torch::optim::AdamOptions(s.learning_rate));
      run.optimizer->load(optimizer_archive);
    }
  } catch (const c10::Error& e) {
    throw Error(path + ": not a readable nvd-train checkpoint (" + torchErrorText(e) + ")");
  }
  return run;
}

}  // namespace nvd::train
