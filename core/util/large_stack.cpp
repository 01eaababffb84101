#include "util/large_stack.h"

#include <pthread.h>

namespace yalta {

namespace {

struct Job {
    const std::function<int()> *work;
    int result = 0;
};

void *runJob(void *argument) {
    Job *job = static_cast<Job *>(argument);
    job->result = (*job->work)();
    return nullptr;
}

} // namespace

int runWithLargeStack(const std::function<int()> &work, std::size_t bytes) {
    Job job{&work};
    pthread_attr_t attributes;
    if (pthread_attr_init(&attributes) != 0)
        return work();
    pthread_t thread;
    bool started = pthread_attr_setstacksize(&attributes, bytes) == 0
                   && pthread_create(&thread, &attributes, runJob, &job) == 0;
    pthread_attr_destroy(&attributes);
    if (!started)
        return work();
    pthread_join(thread, nullptr);
    return job.result;
}

} // namespace yalta
