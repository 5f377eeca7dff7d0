#pragma once
// The roadmap layer's thin SQLite helpers, shared by its two SQLite files: the
// roadmap store (store.cpp) and zone shard files (zone_shard_file.cpp). Every
// failure is an InputError naming the file; `kind` ("roadmap store", "zone
// shard") says what the file was meant to be.
#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>

#include "regrip/core/error.hpp"

namespace regrip::roadmap::detail {

/// A prepared statement that finalizes itself.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql, const std::string& file, const char* kind = "roadmap store")
      : db_(db), file_(file), kind_(kind) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  Stmt& bind(int i, double v) { return check(sqlite3_bind_double(s_, i, v)); }
  Stmt& bind(int i, long long v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& bind(int i, int v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(s_, i, v.c_str(), int(v.size()), SQLITE_TRANSIENT));
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("step");
  }
  void run() {
    step();
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  long long integer(int c) const { return sqlite3_column_int64(s_, c); }
  std::string text(int c) const {
    const auto* t = sqlite3_column_text(s_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  Stmt& check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
    return *this;
  }
  [[noreturn]] void fail(const char* what) {
    throw InputError(file_, "", kind_ + ": SQLite " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
  std::string file_;
  std::string kind_;
};

inline void exec(sqlite3* db, const char* sql, const std::string& file, const char* kind = "roadmap store") {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw InputError(file, "", std::string(kind) + ": " + msg);
  }
}

/// One write transaction: committed by commit(), rolled back if destroyed before.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::string& file, const char* kind = "roadmap store")
      : db_(db), file_(file), kind_(kind) {
    exec(db, "BEGIN IMMEDIATE", file, kind);
  }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    exec(db_, "COMMIT", file_, kind_);
    done_ = true;
  }

 private:
  sqlite3* db_;
  std::string file_;
  const char* kind_;
  bool done_ = false;
};

inline std::string nowIso() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

inline sqlite3* openDb(const std::filesystem::path& file, bool create, const char* kind = "roadmap store") {
  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(file.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError(file.string(), "", std::string("cannot open ") + kind + ": " + msg);
  }
  sqlite3_busy_timeout(db, 5000);
  return db;
}

}  // namespace regrip::roadmap::detail
