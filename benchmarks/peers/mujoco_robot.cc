#include "benchmarks/peers/mujoco_robot.h"

#include <mujoco/mujoco.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

std::string replace_once(std::string text, const std::string& what, const std::string& with,
                         const std::string& context) {
  const auto pos = text.find(what);
  if (pos == std::string::npos) {
    throw std::runtime_error("MuJoCo peer: cannot find '" + what + "' in " + context);
  }
  return text.replace(pos, what.size(), with);
}

}  // namespace

MujocoRobot::MujocoRobot(const std::filesystem::path& urdf, const std::filesystem::path& mesh_dir,
                         double dt, double base_height) {
  // 1. URDF + MuJoCo's compiler extension (mesh folder, no visual geoms, URDF-style inertia)
  std::string xml = read_file(urdf);
  for (std::size_t p = xml.find("package://"); p != std::string::npos; p = xml.find("package://", p)) {
    const auto slash = xml.find("/meshes/", p);
    xml.erase(p, slash + 8 - p);  // keep the bare file name; meshdir resolves it
  }
  const auto robot_open = xml.find('>', xml.find("<robot"));
  xml.insert(robot_open + 1, "\n<mujoco><compiler meshdir=\"" + mesh_dir.string() +
                                 "\" discardvisual=\"true\" fusestatic=\"false\" "
                                 "balanceinertia=\"true\"/></mujoco>\n");
  const auto dir = std::filesystem::temp_directory_path() /
                   ("unipoint_mujoco_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "robot.urdf", xml);
  char err[1024] = "";
  mjModel* urdf_model = mj_loadXML((dir / "robot.urdf").c_str(), nullptr, err, sizeof err);
  if (!urdf_model) throw std::runtime_error(urdf.string() + ": MuJoCo cannot load it: " + err);
  // 2. to MJCF, where a free joint and a floor can be added
  const auto mjcf_path = dir / "robot.xml";
  if (!mj_saveLastXML(mjcf_path.c_str(), urdf_model, err, sizeof err)) {
    mj_deleteModel(urdf_model);
    throw std::runtime_error(std::string("MuJoCo cannot save MJCF: ") + err);
  }
  mj_deleteModel(urdf_model);
  std::string mjcf = read_file(mjcf_path);
  const auto first_body = mjcf.find("<body", mjcf.find("<worldbody>"));
  if (first_body == std::string::npos) throw std::runtime_error("MuJoCo peer: no body in MJCF");
  // the root body: lift it to its standing height (replacing the pos MuJoCo wrote) and free it
  const auto body_end = mjcf.find('>', first_body);
  std::string tag = mjcf.substr(first_body, body_end - first_body);
  const auto pos_attr = tag.find(" pos=\"");
  if (pos_attr != std::string::npos) tag.erase(pos_attr, tag.find('"', pos_attr + 6) + 1 - pos_attr);
  std::ostringstream lifted;
  lifted << tag << " pos=\"0 0 " << base_height + 0.05 << "\"><freejoint/";
  mjcf.replace(first_body, body_end - first_body, lifted.str());
  mjcf = replace_once(mjcf, "<worldbody>",
                      "<worldbody><geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\"/>",
                      mjcf_path.string());
  write_file_atomic(mjcf_path, mjcf);
  model_ = mj_loadXML(mjcf_path.c_str(), nullptr, err, sizeof err);
  if (model_) std::filesystem::remove_all(dir);
  if (!model_) throw std::runtime_error(std::string("MuJoCo cannot load the converted MJCF: ") + err);
  model_->opt.timestep = dt;
  data_ = mj_makeData(model_);
  mj_forward(model_, data_);
}

MujocoRobot::~MujocoRobot() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void MujocoRobot::step() { mj_step(model_, data_); }
int MujocoRobot::num_dofs() const { return model_->nv; }
int MujocoRobot::contacts() const { return data_->ncon; }
double MujocoRobot::base_height() const { return data_->qpos[2]; }

}  // namespace unipoint
