#pragma once

#include <deque>
#include <functional>
#include <list>
#include <map>
#include <set>

#include <QImage>
#include <QObject>
#include <QString>
#include <QThreadPool>

namespace tandem {

/**
 * @brief The frames of a dataset, read on demand off the GUI thread: the one asked for first,
 *        then a few ahead (and the one behind) so that stepping through them finds them read,
 *        in a small cache of the most recently used.
 *
 * image() never blocks: it returns the frame when it is cached, else a null image, and
 * loaded() follows when the frame has been read (failed() when it cannot be). At most two
 * files are read at a time; queued reads far from the frame asked for last are dropped.
 */
class FrameCache : public QObject
{
    Q_OBJECT

public:
    explicit FrameCache(QObject* parent = nullptr);
    ~FrameCache() override;

    /** @brief @p count frames whose files @p pathOf gives; drops the cache and queued reads. */
    void setFrames(int count, std::function<QString(int)> pathOf);
    /** @brief Frame @p index if cached (null otherwise, and then read), and the frames around
     *         it queued. */
    QImage image(int index);
    bool contains(int index) const { return m_cache.count(index) > 0; }
    /** @brief Frames read since setFrames() (a benchmark's and a test's measure). */
    int readCount() const { return m_reads; }

    /** Frames read ahead of the one asked for. */
    static constexpr int kAhead = 3;
    /** Frames kept. */
    static constexpr int kCapacity = 24;

Q_SIGNALS:
    void loaded(int index, const QImage& image);
    void failed(int index, const QString& error);

private:
    void want(int index);
    void startReads();
    void finished(unsigned generation, int index, const QImage& image, const QString& error);
    void touch(int index);

    int m_count = 0;
    std::function<QString(int)> m_pathOf;
    unsigned m_generation = 0;
    std::map<int, QImage> m_cache;
    std::list<int> m_recent; ///< most recently used first
    std::deque<int> m_queue;
    std::set<int> m_reading;
    /** Reads of its own: never queued behind a long job (an evaluation) of the global pool. */
    QThreadPool m_pool;
    int m_reads = 0;
};

} // namespace tandem
