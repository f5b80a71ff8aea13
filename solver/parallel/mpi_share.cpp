#include "solver/parallel/mpi_share.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mpi.h>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ssfsrvm::parallel {

namespace {

bool g_initialised_here = false;

// SSFSRVM_MPI_INIT=1 forces MPI on, =0 keeps it off even under a launcher (a one-task job step of a
// Slurm array, where an MPI without Slurm's PMI support would fail to start).
bool launchedByMpi() {
  const char* force = std::getenv("SSFSRVM_MPI_INIT");
  if (force && std::strcmp(force, "0") == 0) return false;
  if (force && std::strcmp(force, "1") == 0) return true;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// Plane owner: the non-negative remainder of the id (track ids may be negative).
int ownerOf(long id, int size) {
  const long r = id % size;
  return static_cast<int>(r < 0 ? r + size : r);
}

constexpr int kPerPlane = 15;  // A_jk (9, row-major), A_4k (3), viscous (3)

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  int done = 0;
  MPI_Initialized(&done);
  if (done || !launchedByMpi()) return;
  // The run steps its stations (and so calls the exchange) on the runner's worker thread, one thread
  // at a time: MPI_THREAD_SERIALIZED.
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  g_initialised_here = true;
  if (provided < MPI_THREAD_SERIALIZED) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0)
      std::fprintf(stderr, "ssfsrvm: warning: this MPI offers thread level %d only (SERIALIZED wanted); runs call MPI "
                           "from their worker thread\n", provided);
  }
}

MpiSession::~MpiSession() {
  if (!g_initialised_here) return;
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

void MpiSession::abort(int code) {
  if (active()) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

int MpiSession::finishTogether(int code, double deadline_s) {
  if (!active() || worldSize() <= 1) return code;
  MPI_Request req;
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  const double start = MPI_Wtime();
  for (int done = 0; !done;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) break;
    if (code != 0 && MPI_Wtime() - start > deadline_s) {
      std::fprintf(stderr, "ssfsrvm: rank %d: the other ranks did not finish with this one (exit code %d); ending them\n",
                   worldRank(), code);
      abort(code);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int all = code;
  MPI_Allreduce(&code, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return all;
}

bool active() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  return init && !fin;
}

int worldRank() {
  if (!active()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int worldSize() {
  if (!active()) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void barrier() {
  if (active()) MPI_Barrier(MPI_COMM_WORLD);
}

struct MpiStationShare::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  std::vector<int> counts, displs;
  std::vector<double> send, recv;
};

MpiStationShare::MpiStationShare() : impl_(std::make_unique<Impl>()) {
  if (!active()) throw std::runtime_error("MpiStationShare needs MPI initialised (MpiSession)");
  check(MPI_Comm_dup(MPI_COMM_WORLD, &impl_->comm), "MPI_Comm_dup");
  MPI_Comm_rank(impl_->comm, &rank_);
  MPI_Comm_size(impl_->comm, &size_);
  impl_->counts.assign(static_cast<std::size_t>(size_), 0);
  impl_->displs.assign(static_cast<std::size_t>(size_), 0);
}

MpiStationShare::~MpiStationShare() {
  if (impl_->comm != MPI_COMM_NULL && active()) MPI_Comm_free(&impl_->comm);
}

bool MpiStationShare::owns(long plane_id) const { return ownerOf(plane_id, size_) == rank_; }

void MpiStationShare::exchange(const std::vector<long>& ids, std::vector<section::SectionLoads>& loads) {
  const double t0 = MPI_Wtime();
  Impl& m = *impl_;
  std::fill(m.counts.begin(), m.counts.end(), 0);
  for (long id : ids) m.counts[static_cast<std::size_t>(ownerOf(id, size_))] += kPerPlane;
  for (int r = 1; r < size_; ++r)
    m.displs[static_cast<std::size_t>(r)] = m.displs[static_cast<std::size_t>(r - 1)] + m.counts[static_cast<std::size_t>(r - 1)];
  // This rank's planes in station order.
  m.send.clear();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ownerOf(ids[i], size_) != rank_) continue;
    const auto& l = loads[i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m.send.push_back(l.added_mass(a, b));
    for (int a = 0; a < 3; ++a) m.send.push_back(l.rest(a));
    for (int a = 0; a < 3; ++a) m.send.push_back(l.viscous(a));
  }
  m.recv.resize(ids.size() * kPerPlane);
  check(MPI_Allgatherv(m.send.data(), static_cast<int>(m.send.size()), MPI_DOUBLE, m.recv.data(), m.counts.data(),
                       m.displs.data(), MPI_DOUBLE, m.comm),
        "MPI_Allgatherv");
  // Rank r's block holds its planes in station order: walk the stations with a cursor per rank.
  std::vector<int> cursor = m.displs;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    int& c = cursor[static_cast<std::size_t>(ownerOf(ids[i], size_))];
    const double* p = m.recv.data() + c;
    c += kPerPlane;
    auto& l = loads[i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) l.added_mass(a, b) = *p++;
    for (int a = 0; a < 3; ++a) l.rest(a) = *p++;
    for (int a = 0; a < 3; ++a) l.viscous(a) = *p++;
  }
  ++stats_.calls;
  stats_.seconds += MPI_Wtime() - t0;
  stats_.bytes_last = static_cast<double>(m.recv.size() * sizeof(double));
  stats_.bytes_total += stats_.bytes_last;
}

bool MpiStationShare::agreeStop(bool here) {
  int mine = here ? 1 : 0, any = 0;
  check(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, impl_->comm), "MPI_Allreduce");
  return any != 0;
}

namespace {

class MpiSweepChannel : public cases::SweepChannel {
public:
  MpiSweepChannel() {
    if (!active()) throw std::runtime_error("the MPI sweep channel needs MPI initialised (MpiSession)");
    check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "MPI_Comm_dup");
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  ~MpiSweepChannel() override {
    if (comm_ != MPI_COMM_NULL && active()) MPI_Comm_free(&comm_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int index, const std::string& row) override {
    // The index in the tag's place would limit sweeps to MPI_TAG_UB variants: carry it in the message.
    std::string& buf = out_.emplace_back(sizeof(int) + row.size(), '\0');
    std::memcpy(buf.data(), &index, sizeof(int));
    std::memcpy(buf.data() + sizeof(int), row.data(), row.size());
    MPI_Request req;
    check(MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_CHAR, 0, kTag, comm_, &req), "MPI_Isend");
    requests_.push_back(req);
  }
  std::optional<std::pair<int, std::string>> receive(bool wait) override {
    MPI_Status st;
    if (wait) {
      check(MPI_Probe(MPI_ANY_SOURCE, kTag, comm_, &st), "MPI_Probe");
    } else {
      int flag = 0;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kTag, comm_, &flag, &st), "MPI_Iprobe");
      if (!flag) return std::nullopt;
    }
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string buf(static_cast<std::size_t>(n), '\0');
    check(MPI_Recv(buf.data(), n, MPI_CHAR, st.MPI_SOURCE, kTag, comm_, MPI_STATUS_IGNORE), "MPI_Recv");
    int index = 0;
    std::memcpy(&index, buf.data(), sizeof(int));
    return std::make_pair(index, buf.substr(sizeof(int)));
  }
  void finish() override {
    if (!requests_.empty())
      check(MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    requests_.clear();
    MPI_Barrier(comm_);
  }

private:
  static constexpr int kTag = 11;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::deque<std::string> out_;  // send buffers live until finish()
  std::vector<MPI_Request> requests_;
};

}  // namespace

std::unique_ptr<cases::SweepChannel> makeMpiSweepChannel() { return std::make_unique<MpiSweepChannel>(); }

}  // namespace ssfsrvm::parallel
